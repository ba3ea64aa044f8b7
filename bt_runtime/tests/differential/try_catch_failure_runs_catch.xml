<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <TryCatch><TestAction name="a" results="S"/><TestAction name="b" results="F"/><TestAction name="catch" results="R,S"/></TryCatch>
  </BehaviorTree>
</root>
