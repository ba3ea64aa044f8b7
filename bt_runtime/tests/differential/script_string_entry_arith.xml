<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><SetBlackboard value="7" output_key="s"/><Script code="x := s + 1"/></Sequence>
  </BehaviorTree>
</root>
