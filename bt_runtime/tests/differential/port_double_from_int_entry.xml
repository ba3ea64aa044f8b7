<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><CopyInt in="3" out="{i}"/><CopyDouble in="{i}" out="{x}"/></Sequence>
  </BehaviorTree>
</root>
