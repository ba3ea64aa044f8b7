<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><AlwaysSuccess _skipIf="true"/><TestAction name="a" results="R,S"/></Sequence>
  </BehaviorTree>
</root>
