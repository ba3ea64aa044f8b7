<?xml version="1.0"?>
<!-- Test tree: one plan retry with a short wait, then ReachPose guarded like the paper's. -->
<root BTCPP_format="4" main_tree_to_execute="Quick">
  <BehaviorTree ID="Quick">
    <Sequence>
      <Script code="replan := false"/>
      <RecoveryNode number_of_retries="3">
        <Sequence>
          <RecoveryNode number_of_retries="1">
            <ComputePathToPose goal="{goal}" path="{path}"
                               error_code_id="{compute_path_error_code}" error_msg="{compute_path_error_msg}"/>
            <Sleep msec="50"/>
          </RecoveryNode>
          <ReactiveSequence>
            <Inverter _onFailure="replan := true"><GoalUpdated goal="{goal}"/></Inverter>
            <PoseIsFeasible goal="{goal}" path="{path}"/>
            <ReachPose goal="{goal}" path="{path}"
                       error_code_id="{reach_pose_error_code}" error_msg="{reach_pose_error_msg}"/>
          </ReactiveSequence>
        </Sequence>
        <ScriptCondition code="replan == true" _onSuccess="replan := false"/>
      </RecoveryNode>
    </Sequence>
  </BehaviorTree>
</root>
