<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><TestAction name="a" results="S"/><AlwaysSuccess _failureIf="x == 1"/></Sequence>
  </BehaviorTree>
</root>
