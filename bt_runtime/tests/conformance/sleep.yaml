description: Sleep is RUNNING until msec elapsed on the injected clock.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Sleep msec="100"/>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
  - advance_ms: 50
    root: RUNNING
  - advance_ms: 50
    root: SUCCESS
