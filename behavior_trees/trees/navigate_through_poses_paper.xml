<?xml version="1.0"?>
<!--
  NavigateThroughPoses with the paper's tree: the navigator writes {goals} (up to
  max_poses, the paper's "up to five goals"); LoopPoses hands them one at a time to the paper's
  NavigationTask (included from navigate_paper.xml) as {goal}, and its position in the list as
  {waypoint_index}, from which the navigator reports each waypoint's status (COMPLETED, SKIPPED,
  FAILED, PENDING) in the feedback and the result. A failing pose fails the
  loop; the global recovery then runs and the loop starts again from the first pose not yet
  reached (poses within 0.3 m of the robot are skipped).
  Pauses are BT.CPP's Sleep, timed in the tree: Nav2's Wait is the behavior server's action
  and fails without that server.
-->
<root BTCPP_format="4" main_tree_to_execute="NavigateThroughPosesPaper">
  <include path="navigate_paper.xml"/>

  <BehaviorTree ID="NavigateThroughPosesPaper">
    <Sequence name="Root">
      <Script code="replan := false; compute_path_error_code := 0; reach_pose_error_code := 0"/>
      <WaitGoal goal="{goal}" goals="{goals}"/>
      <RecoveryNode number_of_retries="1" name="GlobalRecovery">
        <LoopPoses goals="{goals}" value="{goal}" index="{waypoint_index}" skip_within="0.3">
          <SubTree ID="NavigationTask" _autoremap="true"/>
        </LoopPoses>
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
</root>
