<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="v := 0"/><ReactiveSequence><Script code="v := v + 1"/><Switch4 variable="{v}" case_1="1" case_2="2" case_3="3" case_4="4"><TestAction name="c1" results="R"/><TestAction name="c2" results="R"/><TestAction name="c3" results="S"/><TestAction name="c4" results="S"/><TestAction name="def" results="S"/></Switch4></ReactiveSequence></Sequence>
  </BehaviorTree>
</root>
