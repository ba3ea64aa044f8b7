<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Repeat num_cycles="0"><TestAction name="a" results="S"/></Repeat>
  </BehaviorTree>
</root>
