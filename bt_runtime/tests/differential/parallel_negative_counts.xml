<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Parallel success_count="-1" failure_count="-1"><TestAction name="a" results="S"/><TestAction name="b" results="R,F"/></Parallel>
  </BehaviorTree>
</root>
