description: Nav2 RecoveryNode fails once the retries are used up.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <RecoveryNode number_of_retries="1">
        <TestCondition name="action" results="F"/>
        <TestCondition name="recovery" results="S"/>
      </RecoveryNode>
    </BehaviorTree>
  </root>
ticks:
  - root: FAILURE
    ticked: {action: 2, recovery: 1}
