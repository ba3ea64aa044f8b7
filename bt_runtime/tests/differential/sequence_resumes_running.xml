<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><TestAction name="a" results="S"/><TestAction name="b" results="R,R,S"/><TestAction name="c" results="S"/></Sequence>
  </BehaviorTree>
</root>
