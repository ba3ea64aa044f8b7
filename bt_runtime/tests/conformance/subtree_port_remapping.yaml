description: SubTree ports remap `{parent_key}` both ways.
tree: |
  <root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main">
      <Sequence>
        <Script code="x := 1"/>
        <SubTree ID="Sub" in="{x}" out="{y}"/>
      </Sequence>
    </BehaviorTree>
    <BehaviorTree ID="Sub">
      <Script code="out := in + 41"/>
    </BehaviorTree>
  </root>
ticks:
  - root: SUCCESS
    blackboard: {x: "1", y: "42"}
    absent: [in, out]
