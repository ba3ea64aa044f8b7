<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><WakeAction name="w" results="R,R,S"/><TestAction name="a" results="S"/></Sequence>
  </BehaviorTree>
</root>
