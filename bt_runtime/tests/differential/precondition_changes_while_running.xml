<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="x := x + 1"/><Precondition if="x &lt; 3" else="FAILURE"><TestAction name="a" results="R"/></Precondition></Sequence>
  </BehaviorTree>
</root>
