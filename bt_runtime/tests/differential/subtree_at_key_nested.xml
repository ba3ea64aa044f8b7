<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="g := 1"/><SubTree ID="Mid"/></Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Mid"><SubTree ID="Leaf"/></BehaviorTree><BehaviorTree ID="Leaf"><Sequence><CopyInt in="{@g}" out="{@out}"/><Script code="@g += 1"/></Sequence></BehaviorTree>
</root>
