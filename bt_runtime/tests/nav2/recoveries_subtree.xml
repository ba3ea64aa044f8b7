<!-- Included by main_navigate_through_poses_w_replanning_and_recovery.xml. -->
<root BTCPP_format="4">
  <BehaviorTree ID="Recoveries">
    <RoundRobin>
      <ClearEntireCostmap service_name="local_costmap/clear_entirely_local_costmap"/>
      <Spin spin_dist="1.57"/>
      <Wait wait_duration="5.0"/>
      <BackUp backup_dist="0.30" backup_speed="0.15" error_code_id="{backup_error}"/>
    </RoundRobin>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Recoveries">
      <output_port name="backup_error" type="uint16_t">Error code of the last back-up</output_port>
    </SubTree>
  </TreeNodesModel>
</root>
