<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><ScriptCondition code="1 &lt; 2"/><Fallback><ScriptCondition code="2 &lt; 1"/><Script code="r := 5"/></Fallback></Sequence>
  </BehaviorTree>
</root>
