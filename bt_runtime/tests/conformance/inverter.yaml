description: Inverter swaps SUCCESS and FAILURE.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Inverter><TestCondition name="c" results="S,F"/></Inverter>
    </BehaviorTree>
  </root>
ticks:
  - root: FAILURE
  - root: SUCCESS
