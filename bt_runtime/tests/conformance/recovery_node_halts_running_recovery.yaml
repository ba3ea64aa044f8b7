description: Nav2 RecoveryNode halted while its recovery runs halts the recovery.
rules: [H1, H4]
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <ReactiveSequence>
        <TestCondition name="ok" results="S,F"/>
        <RecoveryNode number_of_retries="1">
          <TestCondition name="action" results="F"/>
          <TestAction name="recovery" results="R"/>
        </RecoveryNode>
      </ReactiveSequence>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
    status: {recovery: RUNNING}
  - root: FAILURE
    halted: {recovery: 1}
