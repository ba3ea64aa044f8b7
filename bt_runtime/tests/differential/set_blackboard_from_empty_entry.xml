<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><CopyInt in="5" out="{x}" _skipIf="true"/><SetBlackboard value="{x}" output_key="y"/></Sequence>
  </BehaviorTree>
</root>
