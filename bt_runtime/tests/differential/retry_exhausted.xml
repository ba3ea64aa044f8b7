<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <RetryUntilSuccessful num_attempts="2"><TestAction name="a" results="F"/></RetryUntilSuccessful>
  </BehaviorTree>
</root>
