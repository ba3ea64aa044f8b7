<?xml version="1.0"?>
<!--
  NavigateThroughPoses in the style of Nav2's default tree, on omninav's servers: every three
  seconds the goals the robot has passed (within 0.7 m) are dropped, marked COMPLETED in
  {waypoint_statuses}, and one path through the remaining ones is planned
  (compute_path_through_poses server); the controller follows the latest path meanwhile.
  Recoveries as navigate_to_pose_nav2_style.xml.

  The navigator writes {goals} (and {waypoint_statuses}, one PENDING status per goal) before the
  first tick, {server_timeout}, and resets the *_error_code keys it is configured for.
-->
<root BTCPP_format="4" main_tree_to_execute="NavigateThroughPosesNav2Style">
  <BehaviorTree ID="NavigateThroughPosesNav2Style">
    <RecoveryNode number_of_retries="6" name="NavigateRecovery">
      <PipelineSequence name="NavigateWithReplanning">
        <PlannerSelector selected_planner="{selected_planner}" default_planner="route" topic_name="planner_selector"/>
        <RateController hz="0.333" name="ReplanEveryThreeSeconds">
          <RecoveryNode number_of_retries="1" name="PlanWithRecovery">
            <ReactiveSequence name="DropPassedGoalsThenPlan">
              <RemovePassedGoals input_goals="{goals}" output_goals="{goals}" radius="0.7"
                                 input_waypoint_statuses="{waypoint_statuses}" output_waypoint_statuses="{waypoint_statuses}"/>
              <ComputePathThroughPoses goals="{goals}" path="{path}" planner_id="{selected_planner}"
                                       error_code_id="{compute_path_error_code}" error_msg="{compute_path_error_msg}"/>
            </ReactiveSequence>
            <Sequence name="PlanningRecovery">
              <WouldAPlannerRecoveryHelp error_code="{compute_path_error_code}"/>
              <ClearEntireCostmap name="ClearObstacles-Planning" service_name="obstacle_layer/clear_entirely_obstacle_layer"/>
            </Sequence>
          </RecoveryNode>
        </RateController>
        <RecoveryNode number_of_retries="1" name="FollowWithRecovery">
          <FollowPath path="{path}" error_code_id="{follow_path_error_code}" error_msg="{follow_path_error_msg}"/>
          <Sequence name="ControllerRecovery">
            <WouldAControllerRecoveryHelp error_code="{follow_path_error_code}"/>
            <ClearEntireCostmap name="ClearObstacles-Control" service_name="obstacle_layer/clear_entirely_obstacle_layer"/>
          </Sequence>
        </RecoveryNode>
      </PipelineSequence>
      <Sequence name="GeneralRecovery">
        <Fallback name="CouldARecoveryHelp">
          <WouldAControllerRecoveryHelp error_code="{follow_path_error_code}"/>
          <WouldAPlannerRecoveryHelp error_code="{compute_path_error_code}"/>
        </Fallback>
        <ReactiveFallback name="UnlessTheGoalsChanged">
          <GoalUpdated/>
          <RoundRobin name="OneRecoveryInTurn">
            <ClearEntireCostmap name="ClearObstacles-General" service_name="obstacle_layer/clear_entirely_obstacle_layer"/>
            <Spin spin_dist="1.57" error_code_id="{spin_error_code}" error_msg="{spin_error_msg}"/>
            <Wait wait_duration="5.0" error_code_id="{wait_error_code}" error_msg="{wait_error_msg}"/>
            <BackUp backup_dist="0.30" backup_speed="0.15" error_code_id="{backup_error_code}" error_msg="{backup_error_msg}"/>
          </RoundRobin>
        </ReactiveFallback>
      </Sequence>
    </RecoveryNode>
  </BehaviorTree>
</root>
