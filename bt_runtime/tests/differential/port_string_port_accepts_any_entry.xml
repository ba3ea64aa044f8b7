<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><CopyString in="abc" out="{x}"/><CopyString in="{x}" out="{y}"/></Sequence>
  </BehaviorTree>
</root>
