description: KeepRunningUntilFailure turns the child's SUCCESS into RUNNING until it fails.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <KeepRunningUntilFailure><TestCondition name="c" results="S,S,F"/></KeepRunningUntilFailure>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
  - root: RUNNING
  - root: FAILURE
    ticked: {c: 3}
