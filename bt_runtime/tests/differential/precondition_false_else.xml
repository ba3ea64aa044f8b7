<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Precondition if="x == 2" else="SUCCESS"><TestAction name="a" results="S"/></Precondition>
  </BehaviorTree>
</root>
