description: A literal SubTree attribute sets the subtree's entry (as a number).
tree: |
  <root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main">
      <Sequence>
        <Script code="count := 0"/>
        <SubTree ID="Sub" n="3" count="{count}"/>
      </Sequence>
    </BehaviorTree>
    <BehaviorTree ID="Sub">
      <Repeat num_cycles="{n}"><Script code="count += 1"/></Repeat>
    </BehaviorTree>
  </root>
ticks:
  - root: SUCCESS
    blackboard: {count: "3"}
