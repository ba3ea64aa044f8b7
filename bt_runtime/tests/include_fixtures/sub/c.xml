<root BTCPP_format="4">
  <include path="deeper/d.xml"/>
  <BehaviorTree ID="C">
    <Script code="@trail := @trail .. 'C'"/>
  </BehaviorTree>
</root>
