description: Timeout halts its RUNNING child and fails once msec elapsed (injected clock).
rules: [H6, H1]
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Timeout msec="100"><TestAction name="a" results="R"/></Timeout>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
  - advance_ms: 50
    root: RUNNING
  - advance_ms: 60
    root: FAILURE
    status: {a: IDLE}
    halted: {a: 1}
    ticked: {a: 2}
