<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Parallel><TestAction name="a" results="R,S"/><TestAction name="b" results="R,R,S"/></Parallel>
  </BehaviorTree>
</root>
