<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ForceFailure><TestAction name="a" results="R,S"/></ForceFailure>
  </BehaviorTree>
</root>
