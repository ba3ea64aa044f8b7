<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Script code="x := 3037000500 * 3037000500"/>
  </BehaviorTree>
</root>
