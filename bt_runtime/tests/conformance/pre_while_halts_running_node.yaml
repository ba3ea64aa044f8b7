description: _while is re-checked while the node runs; false halts it and returns SKIPPED.
rules: [H6, H1]
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Sequence>
        <TestAction name="a" results="R" _while="go"/>
      </Sequence>
    </BehaviorTree>
  </root>
ticks:
  - set: {go: true}
    root: RUNNING
  - set: {go: false}
    root: SKIPPED
    halted: {a: 1}
    status: {a: IDLE}
