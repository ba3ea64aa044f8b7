<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="n := n + 1" _skipIf="n &gt; 1"/><SkipUnlessUpdated entry="n"><TestAction name="a" results="S"/></SkipUnlessUpdated></Sequence>
  </BehaviorTree>
</root>
