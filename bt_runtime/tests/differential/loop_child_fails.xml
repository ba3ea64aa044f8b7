<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <LoopInt queue="1;2;3" value="{v}"><ScriptCondition code="v != 2"/></LoopInt>
  </BehaviorTree>
</root>
