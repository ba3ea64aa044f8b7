description: Halting a control node halts its RUNNING descendants.
rules: [H1, H4]
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <ReactiveSequence>
        <TestCondition name="c" results="S,F"/>
        <Sequence name="outer">
          <Sequence name="inner">
            <TestAction name="a" results="R"/>
          </Sequence>
        </Sequence>
      </ReactiveSequence>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
    status: {outer: RUNNING, inner: RUNNING, a: RUNNING}
  - root: FAILURE
    status: {outer: IDLE, inner: IDLE, a: IDLE}
    halted: {a: 1}
