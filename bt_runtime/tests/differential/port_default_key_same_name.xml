<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="in := 5"/><CopyInt in="{=}" out="{x}"/></Sequence>
  </BehaviorTree>
</root>
