description: Nav2 PipelineSequence re-ticks earlier children while later ones run.
rules: [H3]
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <PipelineSequence>
        <TestAction name="a1" results="R,S,S"/>
        <TestAction name="a2" results="R,S"/>
      </PipelineSequence>
    </BehaviorTree>
  </root>
ticks:
  - root: RUNNING
    status: {a1: RUNNING, a2: IDLE}
  - root: RUNNING
    status: {a1: SUCCESS, a2: RUNNING}
  - root: SUCCESS
    ticked: {a1: 2, a2: 2}
    status: {a1: IDLE, a2: IDLE}
