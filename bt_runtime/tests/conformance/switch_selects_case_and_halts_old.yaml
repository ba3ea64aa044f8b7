description: Switch2 compares variable with the cases (strings, numbers, registered enums) and halts the running case when another is selected.
rules: [H5]
enums: {RED: 5}
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Switch2 variable="{v}" case_1="1" case_2="RED">
        <TestAction name="one" results="R"/>
        <TestAction name="red" results="R"/>
        <TestAction name="default" results="R"/>
      </Switch2>
    </BehaviorTree>
  </root>
ticks:
  - set: {v: "1"}
    root: RUNNING
    status: {one: RUNNING}
  - set: {v: 5}
    root: RUNNING
    status: {one: IDLE, red: RUNNING}
    halted: {one: 1}
  - set: {v: "other"}
    root: RUNNING
    status: {red: IDLE, default: RUNNING}
    halted: {red: 1}
