<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <IfThenElse><TestCondition name="c" results="F"/><TestAction name="t" results="S"/></IfThenElse>
  </BehaviorTree>
</root>
