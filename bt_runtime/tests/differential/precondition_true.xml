<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Precondition if="x == 1" else="FAILURE"><TestAction name="a" results="R,S"/></Precondition>
  </BehaviorTree>
</root>
