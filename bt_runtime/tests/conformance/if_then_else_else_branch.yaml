description: 'IfThenElse: a failing condition selects the third child.'
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <IfThenElse>
        <TestCondition name="c" results="F"/>
        <TestAction name="then" results="S"/>
        <TestAction name="else" results="F"/>
      </IfThenElse>
    </BehaviorTree>
  </root>
ticks:
  - root: FAILURE
    ticked: {then: 0, else: 1}
