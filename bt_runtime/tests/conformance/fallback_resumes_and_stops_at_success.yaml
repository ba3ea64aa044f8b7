description: Fallback resumes a RUNNING child (earlier failures are not re-ticked) and stops at the first SUCCESS.
rules: [H3]
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Fallback>
        <TestCondition name="c" results="F"/>
        <TestAction name="a" results="R,S"/>
        <TestCondition name="c2" results="S"/>
      </Fallback>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
    ticked: {c: 1, a: 1}
  - root: SUCCESS
    ticked: {c: 1, a: 2, c2: 0}
    status: {c: IDLE, a: IDLE}
