<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveFallback><TestCondition name="c" results="F"/><WakeAction name="w" results="R,F"/></ReactiveFallback>
  </BehaviorTree>
</root>
