<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <CopyInt64 in="9000000000" out="{x}"/>
  </BehaviorTree>
</root>
