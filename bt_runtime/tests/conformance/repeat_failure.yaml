description: Repeat stops at the child's FAILURE.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Repeat num_cycles="5"><TestCondition name="c" results="S,F"/></Repeat>
    </BehaviorTree>
  </root>
ticks:
  - root: FAILURE
    ticked: {c: 2}
