<root BTCPP_format="4" main_tree_to_execute="Main">
  <include path="sub/bad_node.xml"/>
  <BehaviorTree ID="Main">
    <SubTree ID="Bad"/>
  </BehaviorTree>
</root>
