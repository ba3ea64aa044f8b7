<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Timeout msec="5000"><TestAction name="a" results="R,R,S"/></Timeout>
  </BehaviorTree>
</root>
