<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <AsyncSequence><TestAction name="a" results="S"/><TestAction name="b" results="S"/><TestAction name="c" results="S"/></AsyncSequence>
  </BehaviorTree>
</root>
