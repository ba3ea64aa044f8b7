<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <CopyInt in="0x10" out="{x}"/>
  </BehaviorTree>
</root>
