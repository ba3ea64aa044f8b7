<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="a := 3.5"/><SetBlackboard value="{a}" output_key="b"/></Sequence>
  </BehaviorTree>
</root>
