<root BTCPP_format="4" main_tree_to_execute="Main">
  <include path="sub/a.xml"/>
  <BehaviorTree ID="Main">
    <Sequence>
      <SubTree ID="A"/>
      <SubTree ID="C"/>
      <SubTree ID="D"/>
      <SubTree ID="E"/>
    </Sequence>
  </BehaviorTree>
</root>
