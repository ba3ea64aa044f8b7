<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <IfThenElse><TestAction name="c" results="R,S"/><TestAction name="t" results="S"/><TestAction name="e" results="S"/></IfThenElse>
  </BehaviorTree>
</root>
