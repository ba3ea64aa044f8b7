<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence><TestCondition name="c" results="S,F"/><TestAction name="a" results="S"/><TestAction name="b" results="R"/></ReactiveSequence>
  </BehaviorTree>
</root>
