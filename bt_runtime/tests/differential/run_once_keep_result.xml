<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <RunOnce then_skip="false"><TestAction name="a" results="F"/></RunOnce>
  </BehaviorTree>
</root>
