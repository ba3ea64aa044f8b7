description: AlwaysSuccess / AlwaysFailure.
tree: |
  <root BTCPP_format="4">
    <BehaviorTree ID="Main">
      <Fallback><AlwaysFailure/><AlwaysSuccess/></Fallback>
    </BehaviorTree>
  </root>
ticks:
  - root: SUCCESS
