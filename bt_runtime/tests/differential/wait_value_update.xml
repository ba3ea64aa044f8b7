<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence><Script code="t := t + 1"/><Script code="v := 7" _skipIf="t != 3"/><WaitValueUpdate entry="v"><TestAction name="a" results="S"/></WaitValueUpdate></ReactiveSequence>
  </BehaviorTree>
</root>
