<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveFallback><TestCondition name="c" results="F,F,S,F"/><TestAction name="a" results="R,R,R,F"/></ReactiveFallback>
  </BehaviorTree>
</root>
