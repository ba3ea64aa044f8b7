<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Script code="x := 'a' .. 0.1 .. ',' .. 1e20 .. ',' .. 2.0"/>
  </BehaviorTree>
</root>
