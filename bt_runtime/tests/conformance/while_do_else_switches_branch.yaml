description: WhileDoElse re-evaluates the condition every tick and halts the branch that is no longer selected.
rules: [H5]
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <WhileDoElse>
        <TestCondition name="c" results="S,F"/>
        <TestAction name="do" results="R"/>
        <TestAction name="else" results="R"/>
      </WhileDoElse>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
    status: {do: RUNNING}
  - root: RUNNING
    status: {do: IDLE, else: RUNNING}
    halted: {do: 1}
    ticked: {c: 2}
