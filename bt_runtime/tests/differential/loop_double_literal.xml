<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <LoopDouble queue="0.5;1.5" value="{v}"><Script code="s := s + v"/></LoopDouble>
  </BehaviorTree>
</root>
