<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <SubTree ID="Sub" a="2.5"/>
  </BehaviorTree>
  <BehaviorTree ID="Sub"><Script code="r := a * 2"/></BehaviorTree>
</root>
