description: Nav2 RoundRobin continues from the child after the last success.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <RoundRobin>
        <TestCondition name="c1" results="F"/>
        <TestCondition name="c2" results="S,F"/>
        <TestCondition name="c3" results="S"/>
      </RoundRobin>
    </BehaviorTree>
  </root>
ticks:
  - root: SUCCESS
    ticked: {c1: 1, c2: 1, c3: 0}
  - root: SUCCESS
    ticked: {c1: 1, c2: 1, c3: 1}
  - root: SUCCESS
    ticked: {c1: 2, c2: 2, c3: 2}
