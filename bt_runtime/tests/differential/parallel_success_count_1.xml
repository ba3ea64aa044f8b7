<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Parallel success_count="1"><TestAction name="a" results="R,R,S"/><TestAction name="b" results="R,S"/></Parallel>
  </BehaviorTree>
</root>
