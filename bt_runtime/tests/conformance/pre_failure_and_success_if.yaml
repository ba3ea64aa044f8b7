description: _failureIf / _successIf decide the status without ticking the node.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Fallback>
        <TestAction name="a" results="S" _failureIf="true"/>
        <TestCondition name="c" results="F" _successIf="true"/>
      </Fallback>
    </BehaviorTree>
  </root>
ticks:
  - root: SUCCESS
    ticked: {a: 0, c: 0}
