<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveFallback><TestCondition name="c" results="F"/><TestCondition name="d" results="F"/></ReactiveFallback>
  </BehaviorTree>
</root>
