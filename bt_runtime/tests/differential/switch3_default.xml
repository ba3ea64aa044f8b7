<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="v := &apos;zz&apos;"/><Switch3 variable="{v}" case_1="a" case_2="b" case_3="c"><TestAction name="a" results="S"/><TestAction name="b" results="S"/><TestAction name="c" results="S"/><TestAction name="def" results="F"/></Switch3></Sequence>
  </BehaviorTree>
</root>
