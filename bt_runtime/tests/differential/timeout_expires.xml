<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Timeout msec="30"><TestAction name="a" results="R"/></Timeout>
  </BehaviorTree>
</root>
