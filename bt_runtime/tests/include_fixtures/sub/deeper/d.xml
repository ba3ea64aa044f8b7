<root BTCPP_format="4">
  <include path="../../shared/e.xml"/>
  <BehaviorTree ID="D">
    <Script code="@trail := @trail .. 'D'"/>
  </BehaviorTree>
</root>
