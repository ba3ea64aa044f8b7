description: Inverter passes RUNNING through.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Inverter><TestAction name="a" results="R,F"/></Inverter>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
  - root: SUCCESS
    status: {a: IDLE}
