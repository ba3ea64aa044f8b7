<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Script code="b := true; b = 1 &lt; 2"/>
  </BehaviorTree>
</root>
