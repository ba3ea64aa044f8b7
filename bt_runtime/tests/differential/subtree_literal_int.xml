<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <SubTree ID="Sub" a="7" b="{y}"/>
  </BehaviorTree>
  <BehaviorTree ID="Sub"><Sequence><CopyInt in="{a}" out="{b}"/><Script code="c := 1"/></Sequence></BehaviorTree>
</root>
