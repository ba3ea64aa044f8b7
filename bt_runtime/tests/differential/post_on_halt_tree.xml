<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence _onHalted="h := 1"><TestAction name="a" results="R"/></Sequence>
  </BehaviorTree>
</root>
