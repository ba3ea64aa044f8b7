<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence><TestCondition name="c" results="S,F"/><Sequence _onHalted="h := 1" _post="p := 1"><TestAction name="a" results="R"/></Sequence></ReactiveSequence>
  </BehaviorTree>
</root>
