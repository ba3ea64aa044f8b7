<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="i := 3"/><CopyString in="{i}" out="{x}"/></Sequence>
  </BehaviorTree>
</root>
