<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ParallelAll max_failures="2"><TestAction name="a" results="F"/><TestAction name="b" results="R,F"/><TestAction name="c" results="S"/></ParallelAll>
  </BehaviorTree>
</root>
