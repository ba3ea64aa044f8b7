<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="n := 2; k := 0"/><Repeat num_cycles="{n}"><Script code="k += 1"/></Repeat></Sequence>
  </BehaviorTree>
</root>
