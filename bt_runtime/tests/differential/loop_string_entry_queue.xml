<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><SetBlackboard value="7;8" output_key="q"/><LoopInt queue="{q}" value="{v}"><AlwaysSuccess/></LoopInt></Sequence>
  </BehaviorTree>
</root>
