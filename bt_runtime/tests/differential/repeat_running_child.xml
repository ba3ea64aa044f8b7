<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Repeat num_cycles="2"><TestAction name="a" results="R,S,R,S"/></Repeat>
  </BehaviorTree>
</root>
