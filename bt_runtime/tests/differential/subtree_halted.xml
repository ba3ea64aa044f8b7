<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence><TestCondition name="c" results="S,F"/><SubTree ID="S"/></ReactiveSequence>
  </BehaviorTree>
  <BehaviorTree ID="S"><Sequence><TestAction name="act" results="R"/></Sequence></BehaviorTree>
</root>
