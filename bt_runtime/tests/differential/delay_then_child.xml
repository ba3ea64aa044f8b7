<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Delay delay_msec="30"><TestAction name="a" results="S"/></Delay>
  </BehaviorTree>
</root>
