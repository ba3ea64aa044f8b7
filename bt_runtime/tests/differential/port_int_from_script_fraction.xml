<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="d := 2.5"/><CopyInt in="{d}" out="{x}"/></Sequence>
  </BehaviorTree>
</root>
