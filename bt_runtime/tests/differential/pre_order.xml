<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <AlwaysSuccess _failureIf="true" _successIf="true" _skipIf="true"/>
  </BehaviorTree>
</root>
