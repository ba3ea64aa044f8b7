<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><SubTree ID="S"/><SubTree ID="S"/></Sequence>
  </BehaviorTree>
  <BehaviorTree ID="S"><TestAction name="act" results="S"/></BehaviorTree>
</root>
