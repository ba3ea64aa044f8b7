description: RetryUntilSuccessful fails after num_attempts failures.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <RetryUntilSuccessful num_attempts="2"><TestCondition name="c" results="F"/></RetryUntilSuccessful>
    </BehaviorTree>
  </root>
ticks:
  - root: FAILURE
    ticked: {c: 2}
