description: IfThenElse with two children returns FAILURE when the condition fails.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <IfThenElse>
        <TestCondition name="c" results="F"/>
        <TestAction name="then" results="S"/>
      </IfThenElse>
    </BehaviorTree>
  </root>
ticks:
  - root: FAILURE
    ticked: {then: 0}
