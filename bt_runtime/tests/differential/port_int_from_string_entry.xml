<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><SetBlackboard value="12" output_key="s"/><CopyInt in="{s}" out="{x}"/></Sequence>
  </BehaviorTree>
</root>
