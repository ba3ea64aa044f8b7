<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="_p := 3; q := 4"/><SubTree ID="Sub" _autoremap="true"/></Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub"><Script code="_p := 9; q := q + 1"/></BehaviorTree>
</root>
