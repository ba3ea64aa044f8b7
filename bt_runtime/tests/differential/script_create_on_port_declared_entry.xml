<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="s := 5"/><CopyString in="{s}" out="{t}"/></Sequence>
  </BehaviorTree>
</root>
