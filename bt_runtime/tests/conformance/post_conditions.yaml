description: _onSuccess, _onFailure and _post run after the node completes.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Sequence>
        <TestCondition name="c1" results="S" _onSuccess="a := 1" _post="p := 1"/>
        <TestCondition name="c2" results="F" _onFailure="b := 2" _onSuccess="never := 1"/>
      </Sequence>
    </BehaviorTree>
  </root>
ticks:
  - root: FAILURE
    blackboard: {a: "1", b: "2", p: "1"}
    absent: [never]
