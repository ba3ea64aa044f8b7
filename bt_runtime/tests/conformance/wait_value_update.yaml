description: WaitValueUpdate is RUNNING until the entry is written.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <WaitValueUpdate entry="{v}"><TestCondition name="c" results="S"/></WaitValueUpdate>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
  - set: {v: 1}
    root: SUCCESS
    ticked: {c: 1}
