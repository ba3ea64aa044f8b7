<!-- Jazzy flavour (BT.CPP 4): selectors choose planner and controller; plan only when needed. -->
<root BTCPP_format="4" main_tree_to_execute="NavigateToPose">
  <BehaviorTree ID="NavigateToPose">
    <RecoveryNode number_of_retries="6" name="Navigate">
      <PipelineSequence name="ReplanAndFollow">
        <ControllerSelector selected_controller="{controller}" default_controller="FollowPath" topic_name="controller_selector"/>
        <PlannerSelector selected_planner="{planner}" default_planner="GridBased" topic_name="planner_selector"/>
        <RateController hz="1.0">
          <RecoveryNode number_of_retries="1" name="Plan">
            <Fallback>
              <ReactiveSequence>
                <Inverter><GlobalUpdatedGoal/></Inverter>
                <IsPathValid path="{path}"/>
              </ReactiveSequence>
              <ComputePathToPose goal="{goal}" path="{path}" planner_id="{planner}" error_code_id="{plan_error}"/>
            </Fallback>
            <ClearEntireCostmap name="ClearGlobal" service_name="global_costmap/clear_entirely_global_costmap"/>
          </RecoveryNode>
        </RateController>
        <RecoveryNode number_of_retries="1" name="Follow">
          <FollowPath path="{path}" controller_id="{controller}" error_code_id="{follow_error}"/>
          <ClearEntireCostmap name="ClearLocal" service_name="local_costmap/clear_entirely_local_costmap"/>
        </RecoveryNode>
      </PipelineSequence>
      <Sequence name="Recover">
        <Fallback>
          <WouldAControllerRecoveryHelp error_code="{follow_error}"/>
          <WouldAPlannerRecoveryHelp error_code="{plan_error}"/>
        </Fallback>
        <ReactiveFallback>
          <GoalUpdated/>
          <RoundRobin>
            <Sequence>
              <ClearEntireCostmap service_name="local_costmap/clear_entirely_local_costmap"/>
              <ClearEntireCostmap service_name="global_costmap/clear_entirely_global_costmap"/>
            </Sequence>
            <Spin spin_dist="1.57" error_code_id="{spin_error}"/>
            <Wait wait_duration="5.0"/>
            <BackUp backup_dist="0.30" backup_speed="0.15" error_code_id="{backup_error}"/>
          </RoundRobin>
        </ReactiveFallback>
      </Sequence>
    </RecoveryNode>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="WouldAControllerRecoveryHelp">
      <input_port name="error_code" type="uint16_t">Error of the controller</input_port>
    </Condition>
    <Condition ID="WouldAPlannerRecoveryHelp">
      <input_port name="error_code" type="uint16_t">Error of the planner</input_port>
    </Condition>
  </TreeNodesModel>
</root>
