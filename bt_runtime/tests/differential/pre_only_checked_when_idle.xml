<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence><Script code="x := x + 1"/><TestAction name="a" results="R,R,S" _skipIf=&quot;x &gt; 1&quot;/></ReactiveSequence>
  </BehaviorTree>
</root>
