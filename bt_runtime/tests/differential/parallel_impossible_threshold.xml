<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Parallel success_count="3"><TestAction name="a" results="S"/><TestAction name="b" results="S"/></Parallel>
  </BehaviorTree>
</root>
