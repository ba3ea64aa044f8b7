description: Parallel with failure_count=1 fails on the first failure and halts the running children.
rules: [H3]
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Parallel failure_count="1">
        <TestAction name="a" results="R"/>
        <TestCondition name="c" results="F"/>
      </Parallel>
    </BehaviorTree>
  </root>
ticks:
  - root: FAILURE
    halted: {a: 1}
    status: {a: IDLE}
