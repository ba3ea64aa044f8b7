<!-- main/rolling flavour: error codes and messages on every action, goals pruned while replanning,
     path truncated near the goal; recoveries in an included file. -->
<root BTCPP_format="4" main_tree_to_execute="NavigateThroughPoses">
  <include path="recoveries_subtree.xml"/>
  <BehaviorTree ID="NavigateThroughPoses">
    <RecoveryNode number_of_retries="6" name="Navigate">
      <PipelineSequence name="ReplanAndFollow">
        <ControllerSelector selected_controller="{controller}" default_controller="FollowPath" topic_name="controller_selector"/>
        <RateController hz="0.333">
          <RecoveryNode number_of_retries="1" name="Plan">
            <ReactiveSequence>
              <RemovePassedGoals input_goals="{goals}" output_goals="{goals}" radius="0.7"/>
              <ComputePathThroughPoses goals="{goals}" path="{raw_path}" planner_id="GridBased"
                                       error_code_id="{compute_path_error_code}" error_msg="{compute_path_error_msg}"/>
              <TruncatePath input_path="{raw_path}" output_path="{path}" distance="0.5"/>
            </ReactiveSequence>
            <Sequence>
              <ClearEntireCostmap service_name="global_costmap/clear_entirely_global_costmap"/>
            </Sequence>
          </RecoveryNode>
        </RateController>
        <RecoveryNode number_of_retries="1" name="Follow">
          <FollowPath path="{path}" controller_id="{controller}"
                      error_code_id="{follow_path_error_code}" error_msg="{follow_path_error_msg}"/>
          <ClearEntireCostmap service_name="local_costmap/clear_entirely_local_costmap"/>
        </RecoveryNode>
      </PipelineSequence>
      <ReactiveFallback name="Recover">
        <GoalUpdated/>
        <SubTree ID="Recoveries" backup_error="{backup_error_code}"/>
      </ReactiveFallback>
    </RecoveryNode>
  </BehaviorTree>
</root>
