<?xml version="1.0"?>
<!--
  The behavior tree of Bernardo et al., Robotics 2023, 12, 170 (Figure 5), for omninav's
  bt_navigator. The navigator writes {goal} (NavigateToPose, RViz goal_pose) before the first
  tick and again, in place, when a new goal preempts; it resets the *_error_code keys to 0, sets
  {server_timeout} from default_server_timeout, and reports the lowest non-zero *_error_code as
  the result's error_code when the tree fails.

  Structure:
  * WaitGoal: the tree starts once the navigator has written {goal}.
  * GlobalRecovery (RecoveryNode, 1 retry): when the navigation task fails all its retries (a
    system failure: a server down, a goal that stays unreachable), GlobalRecoveryAction stops the
    robot and forgets the path, the obstacle memory is cleared, and after a pause the whole
    navigation subtree runs again.
  * NavigationTask (SubTree): every navigation task (plan with ComputePathToPose = the NMPC's
    feasibility check, then ReachPose) is tried up to three times (RecoveryNode
    number_of_retries="3") with contextual recoveries:
      - replan at once when the goal changed or a new obstacle made the pose infeasible
        (flag {replan}, set by _onFailure of the checks);
      - planning failed over obstacles (NO_VALID_PATH 208 / GOAL_OCCUPIED 206 / START_OCCUPIED
        205): clear the detected obstacles (they may be stale) and wait;
      - ReachPose stalled (9202) or was infeasible (9201): clear and wait longer;
      - anything else (a timeout: server absent): wait, then retry.
  * ReachWhileFeasible (ReactiveSequence): GoalUpdated and PoseIsFeasible are checked on every
    tick beside ReachPose, so a new goal or a new obstacle on the path or the goal halts
    ReachPose (its goal is canceled) and the task replans.
  * As in the paper, ReachPose drives the NMPC to the goal itself; the planned {path} is the
    feasibility certificate PoseIsFeasible keeps checking, not a reference to track. (Given
    path="{path}", the controller would chase a pose path_lookahead ahead on it, and a target
    never more than 0.6 m away makes the NMPC drive at a third of its wheel-speed limit: sim1
    took 46 s instead of 29 s.)
  Pauses are BT.CPP's Sleep, timed in the tree: Nav2's Wait is the behavior server's action
  and fails without that server.
-->
<root BTCPP_format="4" main_tree_to_execute="NavigatePaper">

  <BehaviorTree ID="NavigatePaper">
    <Sequence name="Root">
      <Script code="replan := false; compute_path_error_code := 0; reach_pose_error_code := 0"/>
      <WaitGoal goal="{goal}"/>
      <RecoveryNode number_of_retries="1" name="GlobalRecovery">
        <SubTree ID="NavigationTask" _autoremap="true"/>
        <Sequence name="GlobalRecoveryActions">
          <GlobalRecoveryAction path="{path}"/>
          <ForceSuccess>
            <ClearEntireCostmap name="ClearObstacles-Global" service_name="obstacle_layer/clear_entirely_obstacle_layer"/>
          </ForceSuccess>
          <Sleep msec="2000"/>
        </Sequence>
      </RecoveryNode>
    </Sequence>
  </BehaviorTree>

  <BehaviorTree ID="NavigationTask">
    <RecoveryNode number_of_retries="3" name="NavigateWithRetries">
      <Sequence name="PlanAndReach">
        <ComputePathToPose goal="{goal}" path="{path}"
                           error_code_id="{compute_path_error_code}" error_msg="{compute_path_error_msg}"/>
        <ReactiveSequence name="ReachWhileFeasible">
          <Inverter name="GoalUnchanged" _onFailure="replan := true">
            <GoalUpdated goal="{goal}"/>
          </Inverter>
          <PoseIsFeasible goal="{goal}" path="{path}" _onFailure="replan := true"/>
          <ReachPose goal="{goal}"
                     error_code_id="{reach_pose_error_code}" error_msg="{reach_pose_error_msg}"/>
        </ReactiveSequence>
      </Sequence>
      <Fallback name="ContextualRecoveries">
        <ScriptCondition name="Replan" code="replan == true" _onSuccess="replan := false"/>
        <Sequence name="PlanningFailed">
          <ScriptCondition code="compute_path_error_code == 208 || compute_path_error_code == 206 || compute_path_error_code == 205"/>
          <ForceSuccess>
            <ClearEntireCostmap name="ClearObstacles-Plan" service_name="obstacle_layer/clear_entirely_obstacle_layer"/>
          </ForceSuccess>
          <Sleep msec="500"/>
        </Sequence>
        <Sequence name="ReachFailed">
          <ScriptCondition code="reach_pose_error_code == 9202 || reach_pose_error_code == 9201"/>
          <ForceSuccess>
            <ClearEntireCostmap name="ClearObstacles-Reach" service_name="obstacle_layer/clear_entirely_obstacle_layer"/>
          </ForceSuccess>
          <Sleep msec="1000"/>
        </Sequence>
        <Sleep name="WaitAndRetry" msec="1000"/>
      </Fallback>
    </RecoveryNode>
  </BehaviorTree>

</root>
