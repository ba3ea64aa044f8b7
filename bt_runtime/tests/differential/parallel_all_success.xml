<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ParallelAll><TestAction name="a" results="S"/><TestAction name="b" results="R,S"/></ParallelAll>
  </BehaviorTree>
</root>
