description: Precondition checks `if` only while the child is not running; false returns `else`.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Sequence>
        <Precondition if="x > 1" else="FAILURE">
          <TestAction name="a" results="R,S"/>
        </Precondition>
      </Sequence>
    </BehaviorTree>
  </root>
ticks:
  - set: {x: 0}
    root: FAILURE
    ticked: {a: 0}
  - set: {x: 2}
    root: RUNNING
  - set: {x: 0}
    root: SUCCESS
    ticked: {a: 2}
