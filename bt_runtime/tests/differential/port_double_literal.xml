<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <CopyDouble in="2.25" out="{x}"/>
  </BehaviorTree>
</root>
