<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <SubTree ID="Sub" b="{y}"/>
  </BehaviorTree>
  <BehaviorTree ID="Sub"><Sequence><CopyInt in="{a}" out="{b}"/><Script code="c := 1"/></Sequence></BehaviorTree>
  <TreeNodesModel><SubTree ID="Sub"><input_port name="a" default="9"/><output_port name="b"/></SubTree></TreeNodesModel>
</root>
