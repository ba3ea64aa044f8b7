<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <AsyncFallback><TestAction name="a" results="F"/><TestAction name="b" results="F"/><TestAction name="c" results="S"/></AsyncFallback>
  </BehaviorTree>
</root>
