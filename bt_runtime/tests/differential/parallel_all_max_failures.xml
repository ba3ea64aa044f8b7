<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ParallelAll max_failures="1"><TestAction name="a" results="R,F"/><TestAction name="b" results="R,R,S"/></ParallelAll>
  </BehaviorTree>
</root>
