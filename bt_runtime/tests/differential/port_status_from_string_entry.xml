<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><SetBlackboard value="FAILURE" output_key="s"/><CopyStatus in="{s}" out="{x}"/></Sequence>
  </BehaviorTree>
</root>
