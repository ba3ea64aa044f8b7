<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence><TestCondition name="c" results="S,S,F"/><WakeAction name="w" results="R,S"/></ReactiveSequence>
  </BehaviorTree>
</root>
