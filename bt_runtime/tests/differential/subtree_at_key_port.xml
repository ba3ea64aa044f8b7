<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="g := 11"/><SubTree ID="Sub" a="{@g}" b="{@h}"/></Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub"><Sequence><CopyInt in="{a}" out="{b}"/><Script code="c := 1"/></Sequence></BehaviorTree>
</root>
