description: Parallel with success_count=2 succeeds as soon as the second child succeeds (later children are not ticked in that tick) and halts the one still running; completed children are not re-ticked.
rules: [H3]
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Parallel success_count="2">
        <TestAction name="a1" results="R,S"/>
        <TestAction name="a2" results="R,R,S"/>
        <TestAction name="a3" results="R"/>
      </Parallel>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
  - root: RUNNING
    status: {a1: SUCCESS, a2: RUNNING, a3: RUNNING}
  - root: SUCCESS
    ticked: {a1: 2, a2: 3, a3: 2}
    halted: {a3: 1, a1: 0}
    status: {a1: IDLE, a2: IDLE, a3: IDLE}
