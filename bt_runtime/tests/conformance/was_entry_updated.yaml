description: WasEntryUpdated succeeds once per write of the entry.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <WasEntryUpdated entry="{v}"/>
    </BehaviorTree>
  </root>
ticks:
  - root: FAILURE
  - set: {v: 1}
    root: SUCCESS
  - root: FAILURE
