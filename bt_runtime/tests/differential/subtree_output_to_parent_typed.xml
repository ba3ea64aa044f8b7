<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><CopyInt in="1" out="{y}"/><SubTree ID="S" v="{y}"/><CopyInt in="{y}" out="{z}"/></Sequence>
  </BehaviorTree>
  <BehaviorTree ID="S"><Script code="v = 8"/></BehaviorTree>
</root>
