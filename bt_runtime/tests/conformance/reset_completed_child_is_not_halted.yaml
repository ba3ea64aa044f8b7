description: A completed child is reset to IDLE without being halted (no _onHalted).
rules: [H2]
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <ReactiveSequence>
        <TestCondition name="c" results="S,F"/>
        <Sequence>
          <TestAction name="done" results="S" _onHalted="h := 1"/>
          <TestAction name="running" results="R"/>
        </Sequence>
      </ReactiveSequence>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
    status: {done: SUCCESS, running: RUNNING}
  - root: FAILURE
    status: {done: IDLE}
    halted: {done: 0, running: 1}
    absent: [h]
