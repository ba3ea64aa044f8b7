<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <SetBlackboard value="hello" output_key="{x}"/>
  </BehaviorTree>
</root>
