<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence><TestCondition name="c" results="S,S,F,S"/><TestAction name="a" results="R,R,R,S"/></ReactiveSequence>
  </BehaviorTree>
</root>
