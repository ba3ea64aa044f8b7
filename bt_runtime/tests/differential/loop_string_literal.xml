<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <LoopString queue="a;b c;d" value="{v}"><Script code="s := s .. v"/></LoopString>
  </BehaviorTree>
</root>
