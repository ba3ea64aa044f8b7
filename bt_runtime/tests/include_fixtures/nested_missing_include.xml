<root BTCPP_format="4" main_tree_to_execute="Main">
  <include path="sub/includes_missing.xml"/>
  <BehaviorTree ID="Main">
    <SubTree ID="B"/>
  </BehaviorTree>
</root>
