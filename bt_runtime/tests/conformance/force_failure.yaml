description: ForceFailure turns a SUCCESS into FAILURE.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <ForceFailure><TestCondition name="c" results="S"/></ForceFailure>
    </BehaviorTree>
  </root>
ticks:
  - root: FAILURE
