description: RunOnce with then_skip=false keeps returning the status of its only run.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <RunOnce then_skip="false"><TestCondition name="c" results="F,S"/></RunOnce>
    </BehaviorTree>
  </root>
ticks:
  - root: FAILURE
  - root: FAILURE
    ticked: {c: 1}
