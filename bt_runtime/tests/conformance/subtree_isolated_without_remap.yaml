description: Without remapping a SubTree has its own blackboard.
tree: |
  <root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main">
      <SubTree ID="Sub"/>
    </BehaviorTree>
    <BehaviorTree ID="Sub">
      <Script code="local := 1; @global := 5"/>
    </BehaviorTree>
  </root>
ticks:
  - root: SUCCESS
    blackboard: {global: "5"}
    absent: [local]
