<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="n := -3"/><CopyUInt in="{n}" out="{x}"/></Sequence>
  </BehaviorTree>
</root>
