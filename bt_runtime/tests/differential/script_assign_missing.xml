<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Script code="y = 5"/>
  </BehaviorTree>
</root>
