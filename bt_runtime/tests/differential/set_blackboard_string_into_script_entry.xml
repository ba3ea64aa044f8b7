<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="x := 3"/><SetBlackboard value="hello" output_key="x"/></Sequence>
  </BehaviorTree>
</root>
