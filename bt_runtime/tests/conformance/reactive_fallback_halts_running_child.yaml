description: 'ReactiveFallback: when the first child starts succeeding, the RUNNING fallback action is halted.'
rules: [H4, H1]
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <ReactiveFallback>
        <TestCondition name="c" results="F,S"/>
        <TestAction name="a" results="R"/>
      </ReactiveFallback>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
    status: {a: RUNNING}
  - root: SUCCESS
    status: {a: IDLE}
    halted: {a: 1}
