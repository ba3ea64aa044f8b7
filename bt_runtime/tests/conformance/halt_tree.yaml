description: Halting the tree halts every RUNNING node, all become IDLE.
rules: [H7, H1]
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Sequence name="seq">
        <TestAction name="a" results="R"/>
      </Sequence>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
  - halt: true
    status: {seq: IDLE, a: IDLE}
    halted: {a: 1}
