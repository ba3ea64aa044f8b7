<root BTCPP_format="4">
  <!-- relative to this file (sub/), not to main.xml's folder nor the working directory -->
  <include path="c.xml"/>
  <BehaviorTree ID="A">
    <Script code="@trail := 'A'"/>
  </BehaviorTree>
</root>
