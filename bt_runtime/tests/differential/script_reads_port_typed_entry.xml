<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><CopyDouble in="2.5" out="{d}"/><CopyInt in="4" out="{i}"/><Script code="x := d * i; y := i / 2"/></Sequence>
  </BehaviorTree>
</root>
