description: A v3 file (no BTCPP_format) with SequenceStar loads as SequenceWithMemory.
tree: |
  <root main_tree_to_execute="Main">
    <BehaviorTree ID="Main">
      <SequenceStar>
        <TestAction name="a" results="S"/>
        <TestCondition name="c" results="F,S"/>
      </SequenceStar>
    </BehaviorTree>
  </root>
ticks:
  - root: FAILURE
  - root: SUCCESS
    ticked: {a: 1, c: 2}
