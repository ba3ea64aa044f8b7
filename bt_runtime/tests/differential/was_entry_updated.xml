<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="k := k + 1" _skipIf="k &gt; 0"/><Fallback><WasEntryUpdated entry="k"/><Script code="seen := 0"/></Fallback></Sequence>
  </BehaviorTree>
</root>
