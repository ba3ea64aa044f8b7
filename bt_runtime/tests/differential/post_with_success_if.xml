<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <AlwaysFailure _successIf="true" _onSuccess="s := 1" _post="p := 2"/>
  </BehaviorTree>
</root>
