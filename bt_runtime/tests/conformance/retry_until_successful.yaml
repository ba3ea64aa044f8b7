description: RetryUntilSuccessful re-ticks a failing child within one tick until it succeeds.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <RetryUntilSuccessful num_attempts="3"><TestCondition name="c" results="F,F,S"/></RetryUntilSuccessful>
    </BehaviorTree>
  </root>
ticks:
  - root: SUCCESS
    ticked: {c: 3}
