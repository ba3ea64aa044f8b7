<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><CopyInt in="5" out="{x}"/><CopyString in="{x}" out="{y}"/><CopyDouble in="{x}" out="{z}"/></Sequence>
  </BehaviorTree>
</root>
