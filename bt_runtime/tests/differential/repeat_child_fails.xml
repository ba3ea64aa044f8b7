<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Repeat num_cycles="5"><TestAction name="a" results="S,F"/></Repeat>
  </BehaviorTree>
</root>
