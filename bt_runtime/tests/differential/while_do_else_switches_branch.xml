<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <WhileDoElse><TestCondition name="c" results="S,F,S"/><TestAction name="d" results="R"/><TestAction name="e" results="R"/></WhileDoElse>
  </BehaviorTree>
</root>
