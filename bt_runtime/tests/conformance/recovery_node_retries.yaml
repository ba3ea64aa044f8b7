description: Nav2 RecoveryNode runs the recovery after a failure and retries, up to number_of_retries.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <RecoveryNode number_of_retries="2">
        <TestCondition name="action" results="F,F,S"/>
        <TestCondition name="recovery" results="S"/>
      </RecoveryNode>
    </BehaviorTree>
  </root>
ticks:
  - root: SUCCESS
    ticked: {action: 3, recovery: 2}
