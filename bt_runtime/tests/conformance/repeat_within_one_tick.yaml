description: Repeat ticks a synchronous child num_cycles times within one tick.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Repeat num_cycles="3"><TestCondition name="c" results="S"/></Repeat>
    </BehaviorTree>
  </root>
ticks:
  - root: SUCCESS
    ticked: {c: 3}
