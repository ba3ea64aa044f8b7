<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveFallback><TestCondition name="c" results="F,F,S"/><RetryUntilSuccessful num_attempts="4"><TestAction name="a" results="F"/></RetryUntilSuccessful></ReactiveFallback>
  </BehaviorTree>
</root>
