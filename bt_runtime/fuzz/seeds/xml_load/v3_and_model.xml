<root main_tree_to_execute="T">
  <BehaviorTree ID="T">
    <SequenceStar>
      <Parallel success_threshold="1" failure_threshold="1">
        <Action ID="MyAction" goal="{g}"/>
        <Switch2 variable="{v}" case_1="a" case_2="b"><AlwaysSuccess/><AlwaysFailure/><AlwaysSuccess/></Switch2>
      </Parallel>
      <SubTree ID="T2" __shared_blackboard="true"/>
    </SequenceStar>
  </BehaviorTree>
  <BehaviorTree ID="T2"><ForceSuccess><IfThenElse><AlwaysSuccess/><AlwaysFailure/></IfThenElse></ForceSuccess></BehaviorTree>
  <TreeNodesModel>
    <Action ID="MyAction"><input_port name="goal" type="std::string"/></Action>
  </TreeNodesModel>
</root>
