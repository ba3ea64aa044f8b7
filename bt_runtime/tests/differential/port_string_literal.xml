<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <CopyString in="hello world" out="{x}"/>
  </BehaviorTree>
</root>
