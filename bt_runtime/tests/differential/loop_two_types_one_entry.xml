<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><SetBlackboard value="1;2" output_key="q"/><LoopInt queue="{q}" value="{a}"><AlwaysSuccess/></LoopInt><LoopDouble queue="{q}" value="{b}"><AlwaysSuccess/></LoopDouble></Sequence>
  </BehaviorTree>
</root>
