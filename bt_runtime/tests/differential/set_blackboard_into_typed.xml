<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><CopyInt in="5" out="{x}"/><SetBlackboard value="12" output_key="x"/><CopyInt in="{x}" out="{y}"/></Sequence>
  </BehaviorTree>
</root>
