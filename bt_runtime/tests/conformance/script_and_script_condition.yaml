description: Script assigns (numbers, strings with `..`), ScriptCondition evaluates.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Sequence>
        <Script code="x := 3; y := x * 2.5; s := 'a' .. 'b'; x += 1"/>
        <ScriptCondition code="y == 7.5 &amp;&amp; x == 4"/>
      </Sequence>
    </BehaviorTree>
  </root>
ticks:
  - root: SUCCESS
    blackboard: {x: "4", y: "7.5", s: "ab"}
