description: SetBlackboard writes a literal or copies an entry; UnsetBlackboard removes it.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Sequence>
        <SetBlackboard value="42" output_key="k"/>
        <SetBlackboard value="{k}" output_key="copy"/>
        <UnsetBlackboard key="k"/>
      </Sequence>
    </BehaviorTree>
  </root>
ticks:
  - root: SUCCESS
    blackboard: {copy: "42"}
    absent: [k]
