<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><SetBlackboard value="42" output_key="k"/><SetBlackboard value="{k}" output_key="copy"/><UnsetBlackboard key="k"/></Sequence>
  </BehaviorTree>
</root>
