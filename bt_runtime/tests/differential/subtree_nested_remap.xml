<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="x := 4"/><SubTree ID="Mid" m="{x}" r="{res}"/></Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Mid"><SubTree ID="Sub" a="{m}" b="{r}"/></BehaviorTree><BehaviorTree ID="Sub"><Sequence><CopyInt in="{a}" out="{b}"/><Script code="c := 1"/></Sequence></BehaviorTree>
</root>
