<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <LoopInt queue="1;2" value="{v}"><TestAction name="a" results="R,S"/></LoopInt>
  </BehaviorTree>
</root>
