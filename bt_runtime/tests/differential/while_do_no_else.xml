<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <WhileDoElse><TestCondition name="c" results="F"/><TestAction name="d" results="S"/></WhileDoElse>
  </BehaviorTree>
</root>
