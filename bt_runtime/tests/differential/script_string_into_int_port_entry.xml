<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><CopyInt in="4" out="{i}"/><Script code="i = '12'"/><CopyInt in="{i}" out="{j}"/></Sequence>
  </BehaviorTree>
</root>
