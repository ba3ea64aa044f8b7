description: Repeat pauses on RUNNING and continues counting on the next tick.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Repeat num_cycles="2"><TestAction name="a" results="R,S,S"/></Repeat>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
  - root: SUCCESS
    ticked: {a: 3}
