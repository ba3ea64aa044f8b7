description: 'SequenceWithMemory: after a FAILURE the failed child is ticked again, earlier successes are not.'
rules: [H3]
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <SequenceWithMemory>
        <TestAction name="a" results="S"/>
        <TestCondition name="c" results="F,S"/>
      </SequenceWithMemory>
    </BehaviorTree>
  </root>
ticks:
  - root: FAILURE
    ticked: {a: 1, c: 1}
    status: {c: IDLE}
  - root: SUCCESS
    ticked: {a: 1, c: 2}
