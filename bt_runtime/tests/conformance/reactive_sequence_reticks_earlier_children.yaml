description: ReactiveSequence ticks from the first child on every tick; earlier successes are reset to IDLE while a later child runs.
rules: [H4, H2]
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <ReactiveSequence>
        <TestCondition name="c" results="S"/>
        <TestAction name="a" results="R,R,S"/>
      </ReactiveSequence>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
    status: {c: IDLE, a: RUNNING}
  - root: RUNNING
    ticked: {c: 2, a: 2}
  - root: SUCCESS
    ticked: {c: 3, a: 3}
    halted: {a: 0}
