description: ScriptCondition returns FAILURE for a false expression.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <ScriptCondition code="1 > 2"/>
    </BehaviorTree>
  </root>
ticks:
  - root: FAILURE
