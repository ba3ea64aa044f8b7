<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <IfThenElse><TestCondition name="c" results="S"/><TestAction name="t" results="R,S"/><TestAction name="e" results="S"/></IfThenElse>
  </BehaviorTree>
</root>
