description: ForceSuccess turns a FAILURE into SUCCESS.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <ForceSuccess><TestCondition name="c" results="F"/></ForceSuccess>
    </BehaviorTree>
  </root>
ticks:
  - root: SUCCESS
