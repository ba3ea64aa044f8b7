<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <SequenceWithMemory><TestAction name="a" results="S"/><TestAction name="b" results="F,R,S"/><TestAction name="c" results="S"/></SequenceWithMemory>
  </BehaviorTree>
</root>
