<root BTCPP_format="4">
  <BehaviorTree ID="Bad">
    <Sequence>
      <AlwaysSucess/>
    </Sequence>
  </BehaviorTree>
</root>
