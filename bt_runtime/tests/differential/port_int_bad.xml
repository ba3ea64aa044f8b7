<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <CopyInt in="4.5" out="{x}"/>
  </BehaviorTree>
</root>
