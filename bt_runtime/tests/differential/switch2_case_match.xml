<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="v := 2"/><Switch2 variable="{v}" case_1="1" case_2="2"><TestAction name="one" results="S"/><TestAction name="two" results="S"/><TestAction name="def" results="S"/></Switch2></Sequence>
  </BehaviorTree>
</root>
