<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <TryCatch><TestAction name="a" results="S"/><TestAction name="b" results="R,S"/><TestAction name="catch" results="S"/></TryCatch>
  </BehaviorTree>
</root>
