<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Fallback><TestAction name="a" results="F"/><TestAction name="b" results="S"/><TestAction name="c" results="S"/></Fallback>
  </BehaviorTree>
</root>
