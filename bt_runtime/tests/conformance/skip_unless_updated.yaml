description: SkipUnlessUpdated is SKIPPED unless the entry was written since it last looked.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <SkipUnlessUpdated entry="{v}"><TestCondition name="c" results="S"/></SkipUnlessUpdated>
    </BehaviorTree>
  </root>
ticks:
  - root: SKIPPED
  - set: {v: 1}
    root: SUCCESS
  - root: SKIPPED
    ticked: {c: 1}
