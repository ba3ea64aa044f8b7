description: _onHalted runs when a RUNNING node is halted.
rules: [H1]
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <ReactiveSequence>
        <TestCondition name="c" results="S,F"/>
        <TestAction name="a" results="R" _onHalted="h := 1"/>
      </ReactiveSequence>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
    absent: [h]
  - root: FAILURE
    blackboard: {h: "1"}
