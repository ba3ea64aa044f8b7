<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <LoopInt queue="{nothing}" value="{v}"><AlwaysSuccess/></LoopInt>
  </BehaviorTree>
</root>
