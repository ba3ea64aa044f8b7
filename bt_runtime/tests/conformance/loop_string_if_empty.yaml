description: LoopString over an empty literal queue returns if_empty.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <LoopString queue="" value="{s}" if_empty="FAILURE"><AlwaysSuccess/></LoopString>
    </BehaviorTree>
  </root>
ticks:
  - root: FAILURE
