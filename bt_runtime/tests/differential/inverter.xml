<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Inverter><TestAction name="a" results="F"/></Inverter><Inverter><TestAction name="b" results="R,S"/></Inverter></Sequence>
  </BehaviorTree>
</root>
