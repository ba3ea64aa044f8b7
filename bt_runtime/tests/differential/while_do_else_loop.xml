<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <WhileDoElse><TestCondition name="c" results="S,S,F"/><TestAction name="d" results="R,R,S"/><TestAction name="e" results="S"/></WhileDoElse>
  </BehaviorTree>
</root>
