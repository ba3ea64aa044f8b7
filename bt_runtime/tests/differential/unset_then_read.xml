<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="x := 1"/><UnsetBlackboard key="x"/><ScriptCondition code="x == 1"/></Sequence>
  </BehaviorTree>
</root>
