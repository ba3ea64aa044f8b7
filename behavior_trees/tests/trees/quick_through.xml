<?xml version="1.0"?>
<!-- Test tree: every pose of {goals} reached in turn. -->
<root BTCPP_format="4" main_tree_to_execute="QuickThrough">
  <BehaviorTree ID="QuickThrough">
    <LoopPoses goals="{goals}" value="{goal}" index="{waypoint_index}">
      <ReachPose goal="{goal}" error_code_id="{reach_pose_error_code}" error_msg="{reach_pose_error_msg}"/>
    </LoopPoses>
  </BehaviorTree>
</root>
