description: A synchronous action returning RUNNING is an error, as in BT.CPP.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <ReturnRunning/>
    </BehaviorTree>
  </root>
ticks:
  - error: must never return RUNNING
