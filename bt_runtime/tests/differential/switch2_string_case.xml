<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="v := &apos;b&apos;"/><Switch2 variable="{v}" case_1="a" case_2="b"><TestAction name="a" results="S"/><TestAction name="b" results="S"/><TestAction name="def" results="S"/></Switch2></Sequence>
  </BehaviorTree>
</root>
