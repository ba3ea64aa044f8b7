description: Delay is RUNNING for delay_msec, then ticks its child in the same tick the delay expires.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Delay delay_msec="100"><TestCondition name="c" results="S"/></Delay>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
    ticked: {c: 0}
  - advance_ms: 99
    root: RUNNING
    ticked: {c: 0}
  - advance_ms: 1
    root: SUCCESS
    ticked: {c: 1}
