description: ParallelAll completes only when all children completed; FAILURE if at least max_failures failed.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <ParallelAll max_failures="1">
        <TestAction name="a" results="R,S"/>
        <TestCondition name="c" results="F"/>
      </ParallelAll>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
    ticked: {a: 1, c: 1}
  - root: FAILURE
    ticked: {a: 2, c: 1}
