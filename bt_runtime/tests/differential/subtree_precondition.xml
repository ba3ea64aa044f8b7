<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <SubTree ID="S" _skipIf="true"/>
  </BehaviorTree>
  <BehaviorTree ID="S"><TestAction name="act" results="S"/></BehaviorTree>
</root>
