<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><CopyInt in="1" out="{e}" _skipIf="true"/><Script code="x := e + 1"/></Sequence>
  </BehaviorTree>
</root>
