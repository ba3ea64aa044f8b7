<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <CopyString in="{v}" out="{x}"/>
  </BehaviorTree>
</root>
