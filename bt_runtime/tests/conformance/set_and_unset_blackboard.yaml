description: >
  SetBlackboard writes a literal or copies an entry; UnsetBlackboard removes it. Measured on
  BT.CPP 4.10 (also a differential case): `value="{k}"` declares `k` at load as an untyped
  entry, and a string written by SetBlackboard into an existing untyped entry leaves it empty
  (TreeSettings::set_blackboard_empties_untyped_entries), so the copy finds `k` empty: FAILURE.
  A literal into a key no port declares is kept.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Fallback>
        <Sequence>
          <SetBlackboard value="42" output_key="k"/>
          <SetBlackboard value="{k}" output_key="copy"/>
        </Sequence>
        <Sequence>
          <SetBlackboard value="7" output_key="fresh"/>
          <UnsetBlackboard key="k"/>
        </Sequence>
      </Fallback>
    </BehaviorTree>
  </root>
ticks:
  - root: SUCCESS
    blackboard: {fresh: "7"}
    absent: [k, copy]
