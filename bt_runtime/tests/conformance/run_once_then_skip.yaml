description: RunOnce runs the child once; later ticks are SKIPPED.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <RunOnce><TestCondition name="c" results="F,S"/></RunOnce>
    </BehaviorTree>
  </root>
ticks:
  - root: FAILURE
  - root: SKIPPED
    ticked: {c: 1}
