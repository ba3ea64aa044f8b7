description: LoopInt pops one value per tick into `value`; an empty queue returns if_empty.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Sequence>
        <Script code="sum := 0"/>
        <LoopInt queue="1;2;3" value="{v}">
          <Script code="sum += v"/>
        </LoopInt>
      </Sequence>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
  - root: RUNNING
  - root: RUNNING
  - root: SUCCESS
    blackboard: {sum: "6", v: "3"}
