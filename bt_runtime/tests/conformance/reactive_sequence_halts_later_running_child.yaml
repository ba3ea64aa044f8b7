description: 'ReactiveSequence: when an earlier child becomes RUNNING, a later RUNNING child is halted.'
rules: [H4]
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <ReactiveSequence>
        <TestAction name="first" results="S,R"/>
        <TestAction name="second" results="R"/>
      </ReactiveSequence>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
    status: {first: IDLE, second: RUNNING}
  - root: RUNNING
    status: {first: RUNNING, second: IDLE}
    halted: {second: 1}
