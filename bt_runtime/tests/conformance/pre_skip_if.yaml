description: _skipIf skips a node without ticking it; a Sequence of only skipped children is SKIPPED.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Sequence>
        <TestCondition name="c" results="S" _skipIf="skip"/>
      </Sequence>
    </BehaviorTree>
  </root>
ticks:
  - set: {skip: true}
    root: SKIPPED
    ticked: {c: 0}
    status: {c: IDLE}
  - set: {skip: false}
    root: SUCCESS
    ticked: {c: 1}
