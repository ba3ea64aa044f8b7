<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Fallback><AlwaysFailure _post="p := 1"/><AlwaysSuccess _post="q := 2"/></Fallback>
  </BehaviorTree>
</root>
