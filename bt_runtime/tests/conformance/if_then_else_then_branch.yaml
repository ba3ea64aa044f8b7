description: IfThenElse evaluates the condition once and then only ticks the chosen branch until it completes.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <IfThenElse>
        <TestCondition name="c" results="S"/>
        <TestAction name="then" results="R,S"/>
        <TestAction name="else" results="S"/>
      </IfThenElse>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
  - root: SUCCESS
    ticked: {c: 1, then: 2, else: 0}
