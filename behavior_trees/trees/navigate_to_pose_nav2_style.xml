<?xml version="1.0"?>
<!--
  NavigateToPose in the style of Nav2's default tree, on omninav's servers: a path is planned
  once a second while the controller follows the latest one, with contextual recoveries and a
  round of general ones.

  * NavigateRecovery (RecoveryNode, 6 retries) around the whole navigation.
  * NavigateWithReplanning (PipelineSequence): the planner choice (PlannerSelector: "route", the
    global route, until a name arrives on `planner_selector`), then, at most once a second
    (RateController), ComputePathToPose -> {path}; FollowPath keeps tracking {path} and is sent
    every new one in place (follow_path server).
  * Contextual recoveries: a planning failure a recovery can fix clears the obstacle memory once
    and plans again; the same for a controller failure.
  * General recoveries (when a planner or controller recovery could help at all): unless the goal
    changed meanwhile, one of clear / spin / wait / back up in turn (RoundRobin), then the whole
    navigation again. Spin, Wait and BackUp are the behavior server's.

  The navigator writes {goal} before the first tick and in place on preemption, {server_timeout},
  and resets the *_error_code keys it is configured for (error_code_name_prefixes: this tree
  uses compute_path, follow_path, spin, wait, backup).
-->
<root BTCPP_format="4" main_tree_to_execute="NavigateToPoseNav2Style">
  <BehaviorTree ID="NavigateToPoseNav2Style">
    <RecoveryNode number_of_retries="6" name="NavigateRecovery">
      <PipelineSequence name="NavigateWithReplanning">
        <PlannerSelector selected_planner="{selected_planner}" default_planner="route" topic_name="planner_selector"/>
        <RateController hz="1.0" name="ReplanAtOneHertz">
          <RecoveryNode number_of_retries="1" name="PlanWithRecovery">
            <ComputePathToPose goal="{goal}" path="{path}" planner_id="{selected_planner}"
                               error_code_id="{compute_path_error_code}" error_msg="{compute_path_error_msg}"/>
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
        <ReactiveFallback name="UnlessTheGoalChanged">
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
