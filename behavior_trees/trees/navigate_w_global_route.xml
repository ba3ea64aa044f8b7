<?xml version="1.0"?>
<!--
  Beyond the paper (its future work): the paper's tree (navigate_paper.xml) plus a global route
  for local minima. When ReachPose stalls (STALLED 9202: the corridor's local minimum, where
  the NMPC alone cannot get around the obstacle circles) or the NMPC's feasibility check already
  refuses the direct path (ComputePathToPose NO_VALID_PATH 208, as in paper_corridor), the
  recovery switches the task to route mode ({use_route}): ComputePathToPose with planner_id="route" asks nmpc_controller for a
  global route around the (inflated) obstacle circles, and ReachPose drives to the goal along it
  (path="{route}": the NMPC tracks a pose path_lookahead ahead on the route, the goal itself at
  the end), still guarded by GoalUpdated and PoseIsFeasible on every tick; a new obstacle or
  goal replans the route. (Handing the route's 0.1 m-spaced poses one by one to ReachPose made
  the robot stop at each: 280 s through the corridor against 73 s along the route.) Keys as in
  navigate_paper.xml, plus {route}.
  A replan (ReplanOnNewObstacles) does not use up one of the three retries: a new goal, a
  path that a newly seen obstacle cuts (PoseIsFeasible) or, along the route, a lookahead pose
  inside a newly seen circle (ReachPose INFEASIBLE 9201) is new information, and with
  obstacles from the lasers only the far side of every obstacle is new information (at most
  30 replans per retry).
  The default tree of bt_navigator, `omninav demo` and the launch file. With obstacles from the
  lasers only, the route is planned on what nmpc_controller remembers having seen (its obstacle
  memory, not only the latest scan circles); every clear of the obstacle layer also clears that
  memory (nmpc_controller/clear_entirely_obstacle_memory), so a stale circle cannot keep a route
  blocked.
  Pauses are BT.CPP's Sleep, timed in the tree: Nav2's Wait is the behavior server's action
  and fails without that server.
-->
<root BTCPP_format="4" main_tree_to_execute="NavigateWithGlobalRoute">

  <BehaviorTree ID="NavigateWithGlobalRoute">
    <Sequence name="Root">
      <Script code="replan := false; use_route := false; compute_path_error_code := 0; reach_pose_error_code := 0"/>
      <WaitGoal goal="{goal}"/>
      <RecoveryNode number_of_retries="1" name="GlobalRecovery">
        <SubTree ID="NavigationTaskWithRoute" _autoremap="true"/>
        <Sequence name="GlobalRecoveryActions">
          <GlobalRecoveryAction path="{path}"/>
          <ForceSuccess>
            <ClearEntireCostmap name="ClearObstacles-Global" service_name="obstacle_layer/clear_entirely_obstacle_layer"/>
          </ForceSuccess>
          <ForceSuccess>
            <ClearEntireCostmap name="ClearRouteMemory-Global" service_name="nmpc_controller/clear_entirely_obstacle_memory"/>
          </ForceSuccess>
          <Sleep msec="2000"/>
        </Sequence>
      </RecoveryNode>
    </Sequence>
  </BehaviorTree>

  <BehaviorTree ID="NavigationTaskWithRoute">
    <RecoveryNode number_of_retries="3" name="NavigateWithRetries">
      <RecoveryNode number_of_retries="30" name="ReplanOnNewObstacles">
        <IfThenElse name="DirectOrRoute">
          <ScriptCondition code="use_route == true"/>
          <!-- route mode: the global route as the reference path to the goal -->
          <Sequence name="FollowRoute">
            <Script code="compute_path_error_code := 0; reach_pose_error_code := 0"/>
            <ComputePathToPose goal="{goal}" path="{route}" planner_id="route"
                               error_code_id="{compute_path_error_code}" error_msg="{compute_path_error_msg}"/>
            <ReactiveSequence name="FollowRouteWhileFeasible">
              <Inverter name="GoalUnchanged" _onFailure="replan := true">
                <GoalUpdated goal="{goal}"/>
              </Inverter>
              <PoseIsFeasible goal="{goal}" path="{route}" _onFailure="replan := true"/>
              <ReachPose goal="{goal}" path="{route}"
                         error_code_id="{reach_pose_error_code}" error_msg="{reach_pose_error_msg}"/>
            </ReactiveSequence>
          </Sequence>
          <!-- direct mode: the paper's plan and reach -->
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
        </IfThenElse>
        <!-- new information, not a failure: plan again at once, without using up a retry -->
        <ScriptCondition name="Replan"
                         code="replan == true || (use_route == true &amp;&amp; reach_pose_error_code == 9201)"
                         _onSuccess="replan := false; reach_pose_error_code := 0"/>
      </RecoveryNode>
      <Fallback name="ContextualRecoveries">
        <Sequence name="LocalMinimum-SwitchToRoute">
          <ScriptCondition code="(reach_pose_error_code == 9202 || compute_path_error_code == 208) &amp;&amp; use_route == false"/>
          <Script code="use_route := true"/>
        </Sequence>
        <Sequence name="PlanningFailed">
          <ScriptCondition code="compute_path_error_code == 208 || compute_path_error_code == 206 || compute_path_error_code == 205"/>
          <ForceSuccess>
            <ClearEntireCostmap name="ClearObstacles-Plan" service_name="obstacle_layer/clear_entirely_obstacle_layer"/>
          </ForceSuccess>
          <ForceSuccess>
            <ClearEntireCostmap name="ClearRouteMemory-Plan" service_name="nmpc_controller/clear_entirely_obstacle_memory"/>
          </ForceSuccess>
          <Sleep msec="500"/>
        </Sequence>
        <Sequence name="ReachFailed">
          <ScriptCondition code="reach_pose_error_code == 9202 || reach_pose_error_code == 9201"/>
          <ForceSuccess>
            <ClearEntireCostmap name="ClearObstacles-Reach" service_name="obstacle_layer/clear_entirely_obstacle_layer"/>
          </ForceSuccess>
          <ForceSuccess>
            <ClearEntireCostmap name="ClearRouteMemory-Reach" service_name="nmpc_controller/clear_entirely_obstacle_memory"/>
          </ForceSuccess>
          <Sleep msec="1000"/>
        </Sequence>
        <Sleep name="WaitAndRetry" msec="1000"/>
      </Fallback>
    </RecoveryNode>
  </BehaviorTree>

</root>
