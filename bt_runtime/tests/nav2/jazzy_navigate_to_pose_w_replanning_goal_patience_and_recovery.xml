<!-- Jazzy flavour, goal-patience variant: when the new path is much longer near the goal, stop and wait
     for the way to clear instead of detouring. -->
<root BTCPP_format="4" main_tree_to_execute="NavigateToPose">
  <BehaviorTree ID="NavigateToPose">
    <RecoveryNode number_of_retries="6" name="Navigate">
      <PipelineSequence name="ReplanAndFollow">
        <RateController hz="1.0">
          <RecoveryNode number_of_retries="1" name="Plan">
            <ComputePathToPose goal="{goal}" path="{path}" planner_id="GridBased"/>
            <ClearEntireCostmap service_name="global_costmap/clear_entirely_global_costmap"/>
          </RecoveryNode>
        </RateController>
        <ReactiveSequence name="FollowWithPatience">
          <PathLongerOnApproach path="{path}" prox_len="3.0" length_factor="2.0">
            <RetryUntilSuccessful num_attempts="1">
              <SequenceWithMemory name="StopAndWait">
                <CancelControl service_name="follow_path"/>
                <Wait wait_duration="5"/>
              </SequenceWithMemory>
            </RetryUntilSuccessful>
          </PathLongerOnApproach>
          <RecoveryNode number_of_retries="1" name="Follow">
            <FollowPath path="{path}" controller_id="FollowPath"/>
            <ClearEntireCostmap service_name="local_costmap/clear_entirely_local_costmap"/>
          </RecoveryNode>
        </ReactiveSequence>
      </PipelineSequence>
      <ReactiveFallback name="Recover">
        <GoalUpdated/>
        <SubTree ID="Recoveries" _autoremap="true"/>
      </ReactiveFallback>
    </RecoveryNode>
  </BehaviorTree>
  <BehaviorTree ID="Recoveries">
    <RoundRobin>
      <Sequence>
        <ClearEntireCostmap service_name="local_costmap/clear_entirely_local_costmap"/>
        <ClearEntireCostmap service_name="global_costmap/clear_entirely_global_costmap"/>
      </Sequence>
      <Spin spin_dist="1.57"/>
      <Wait wait_duration="5.0"/>
      <BackUp backup_dist="0.30" backup_speed="0.15"/>
    </RoundRobin>
  </BehaviorTree>
</root>
