<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="b := 1 &lt; 2"/><CopyBool in="{b}" out="{x}"/></Sequence>
  </BehaviorTree>
</root>
