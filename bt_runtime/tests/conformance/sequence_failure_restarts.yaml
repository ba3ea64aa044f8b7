description: 'Sequence: a FAILURE resets all children; the next tick starts from the first child.'
rules: [H3]
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Sequence>
        <TestAction name="a" results="S"/>
        <TestCondition name="c" results="F,S"/>
      </Sequence>
    </BehaviorTree>
  </root>
ticks:
  - root: FAILURE
    status: {a: IDLE, c: IDLE}
    ticked: {a: 1, c: 1}
  - root: SUCCESS
    ticked: {a: 2, c: 2}
