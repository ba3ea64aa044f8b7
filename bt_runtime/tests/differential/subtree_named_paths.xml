<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><SubTree ID="S" name="first"/><SubTree ID="S" name="second"/></Sequence>
  </BehaviorTree>
  <BehaviorTree ID="S"><TestAction name="act" results="R,S"/></BehaviorTree>
</root>
