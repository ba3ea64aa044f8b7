description: ReactiveSequence re-ticks the condition every tick; when it fails, the RUNNING action is halted.
rules: [H4, H1]
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <ReactiveSequence>
        <TestCondition name="c" results="S,F"/>
        <TestAction name="a" results="R"/>
      </ReactiveSequence>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
    status: {a: RUNNING}
    ticked: {c: 1, a: 1}
  - root: FAILURE
    status: {a: IDLE, c: IDLE}
    ticked: {c: 2, a: 1}
    halted: {a: 1}
