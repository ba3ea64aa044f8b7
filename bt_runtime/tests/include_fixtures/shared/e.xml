<root BTCPP_format="4">
  <BehaviorTree ID="E">
    <Script code="@trail := @trail .. 'E'"/>
  </BehaviorTree>
</root>
