description: Timeout returns the child's status when it completes in time.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Timeout msec="100"><TestAction name="a" results="R,S"/></Timeout>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
  - advance_ms: 99
    root: SUCCESS
    halted: {a: 0}
