<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <SubTree ID="Sub" a="hello"/>
  </BehaviorTree>
  <BehaviorTree ID="Sub"><Script code="r := a .. '!'"/></BehaviorTree>
</root>
