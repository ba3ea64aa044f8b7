<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="NavigateRecovery">
      <Script code="goal_x := 3.0; goal_y := -1.5; goal_seq := 1; retries := 0; last_seq := -1; path_len := 0.0; error_code := 0"/>
      <Fallback name="RecoveryFallback">
        <ReactiveSequence name="NavigateWithReplanning">
          <ScriptCondition name="GoalValid" code="goal_seq &gt; 0"/>
          <Fallback name="GoalUpdated">
            <ScriptCondition code="goal_seq == last_seq" _skipIf="last_seq == -1"/>
            <Script code="last_seq := goal_seq; replan := true"/>
          </Fallback>
          <SubTree ID="ComputePathToPose" goal_x="{goal_x}" goal_y="{goal_y}" path_len="{path_len}" replan="{replan}"/>
          <SubTree ID="FollowPath" _autoremap="true"/>
        </ReactiveSequence>
        <Sequence name="RecoveryActions">
          <ScriptCondition name="WouldARecoveryHelp" code="error_code != 0"/>
          <SubTree ID="Recoveries" retries="{retries}"/>
        </Sequence>
      </Fallback>
      <Script code="retries := 0" _skipIf="retries == 0"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="ComputePathToPose">
    <Sequence name="PlanWithRateLimit">
      <Fallback>
        <ScriptCondition name="IsPathValid" code="!replan &amp;&amp; path_len &gt; 0"/>
        <Sequence name="ComputePath">
          <Script code="dx := goal_x - 0.5; dy := goal_y + 0.25"/>
          <Script code="path_len := dx * dx + dy * dy; replan := false"/>
          <ScriptCondition code="path_len &gt; 0.01"/>
        </Sequence>
      </Fallback>
      <ForceSuccess>
        <Precondition if="path_len &gt; 100" else="SUCCESS">
          <AlwaysFailure/>
        </Precondition>
      </ForceSuccess>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="FollowPath">
    <Sequence name="FollowPathWithChecks">
      <Script code="error_code := 0; progress := path_len * 0.5"/>
      <IfThenElse>
        <ScriptCondition name="GoalReached" code="progress &gt;= path_len"/>
        <Script code="done := true"/>
        <Fallback>
          <Sequence>
            <ScriptCondition name="IsStuck" code="progress &lt; 0"/>
            <Script code="error_code := 105"/>
          </Sequence>
          <ForceSuccess><ScriptCondition name="ControllerOk" code="error_code == 0"/></ForceSuccess>
        </Fallback>
      </IfThenElse>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Recoveries">
    <Sequence name="RecoveryRound">
      <Script code="retries += 1"/>
      <ReactiveFallback>
        <ScriptCondition name="ClearCostmaps" code="retries &gt; 3"/>
        <RetryUntilSuccessful num_attempts="2">
          <Script name="Spin" code="spun := 1.57"/>
        </RetryUntilSuccessful>
      </ReactiveFallback>
      <Sequence>
        <Script name="Wait" code="waited := 5"/>
        <Script name="BackUp" code="backed := 0.3"/>
      </Sequence>
    </Sequence>
  </BehaviorTree>
</root>
