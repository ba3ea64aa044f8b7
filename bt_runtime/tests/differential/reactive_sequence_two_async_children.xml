<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence><TestAction name="a" results="R,S"/><TestAction name="b" results="R,S"/></ReactiveSequence>
  </BehaviorTree>
</root>
