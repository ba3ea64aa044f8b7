<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="v := GREEN"/><Switch2 variable="{v}" case_1="RED" case_2="GREEN"><TestAction name="red" results="S"/><TestAction name="green" results="S"/><TestAction name="def" results="S"/></Switch2></Sequence>
  </BehaviorTree>
</root>
