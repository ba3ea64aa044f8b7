<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><CopyInt in="4" out="{i}"/><Script code="i = 2.5"/></Sequence>
  </BehaviorTree>
</root>
