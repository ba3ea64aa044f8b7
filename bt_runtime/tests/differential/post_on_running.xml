<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence _post="p := p + 1"><TestAction name="a" results="R,S"/></Sequence>
  </BehaviorTree>
</root>
