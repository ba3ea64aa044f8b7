<root BTCPP_format="4">
  <BehaviorTree ID="Bad">
    <Sequence>
      <ReachPose/>
      <NoSuchNode/>
    </Sequence>
  </BehaviorTree>
</root>
