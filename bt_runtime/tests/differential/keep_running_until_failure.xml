<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <KeepRunningUntilFailure><TestAction name="a" results="S,S,R,F"/></KeepRunningUntilFailure>
  </BehaviorTree>
</root>
