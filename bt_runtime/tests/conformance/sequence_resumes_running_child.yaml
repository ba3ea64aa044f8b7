description: Sequence resumes the RUNNING child without re-ticking earlier successes; SUCCESS resets every child.
rules: [H3]
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Sequence name="seq">
        <TestCondition name="c1" results="S"/>
        <TestAction name="a" results="R,S"/>
        <TestCondition name="c2" results="S"/>
      </Sequence>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
    status: {seq: RUNNING, c1: SUCCESS, a: RUNNING, c2: IDLE}
    ticked: {c1: 1, a: 1, c2: 0}
  - root: SUCCESS
    status: {seq: IDLE, c1: IDLE, a: IDLE, c2: IDLE}
    ticked: {c1: 1, a: 2, c2: 1}
