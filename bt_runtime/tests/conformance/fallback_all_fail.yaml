description: Fallback fails when every child fails, each ticked once.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Fallback>
        <TestCondition name="c1" results="F"/>
        <TestCondition name="c2" results="F"/>
      </Fallback>
    </BehaviorTree>
  </root>
ticks:
  - root: FAILURE
    ticked: {c1: 1, c2: 1}
