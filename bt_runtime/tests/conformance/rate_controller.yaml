description: Nav2 RateController ticks its child at most hz times per second (injected clock).
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <PipelineSequence>
        <RateController hz="10"><TestCondition name="c" results="S"/></RateController>
        <TestAction name="a" results="R"/>
      </PipelineSequence>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
    ticked: {c: 1}
  - advance_ms: 50
    root: RUNNING
    ticked: {c: 1}
  - advance_ms: 60
    root: RUNNING
    ticked: {c: 2}
