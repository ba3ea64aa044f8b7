description: Nav2 SingleTrigger ticks its child once while it stays active, then fails.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <PipelineSequence>
        <SingleTrigger><TestCondition name="c" results="S"/></SingleTrigger>
        <TestAction name="a" results="R"/>
      </PipelineSequence>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
  - root: FAILURE
    ticked: {c: 1}
