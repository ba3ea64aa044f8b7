<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <SubTree ID="S" a="42"/>
  </BehaviorTree>
  <BehaviorTree ID="S"><CopyString in="{a}" out="{r}"/></BehaviorTree>
</root>
