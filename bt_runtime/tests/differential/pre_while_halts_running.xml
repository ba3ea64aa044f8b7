<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence><Script code="x := x + 1"/><Sequence _while="x &lt; 3"><TestAction name="a" results="R"/></Sequence></ReactiveSequence>
  </BehaviorTree>
</root>
