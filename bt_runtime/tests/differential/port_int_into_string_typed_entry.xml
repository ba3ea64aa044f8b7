<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><CopyString in="abc" out="{x}"/><CopyInt in="5" out="{x}"/></Sequence>
  </BehaviorTree>
</root>
