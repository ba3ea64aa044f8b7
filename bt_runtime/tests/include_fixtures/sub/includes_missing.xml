<root BTCPP_format="4">
  <BehaviorTree ID="B">
    <AlwaysSuccess/>
  </BehaviorTree>
  <include path="gone/missing_too.xml"/>
</root>
