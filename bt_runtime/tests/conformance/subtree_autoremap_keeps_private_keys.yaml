description: _autoremap shares every key with the parent except `_private` ones.
tree: |
  <root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main">
      <SubTree ID="Sub" _autoremap="true"/>
    </BehaviorTree>
    <BehaviorTree ID="Sub">
      <Script code="z := 7; _p := 1"/>
    </BehaviorTree>
  </root>
ticks:
  - root: SUCCESS
    blackboard: {z: "7"}
    absent: [_p]
