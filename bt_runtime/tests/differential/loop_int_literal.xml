<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <LoopInt queue="1;2;3" value="{v}"><Script code="s := s + v"/></LoopInt>
  </BehaviorTree>
</root>
