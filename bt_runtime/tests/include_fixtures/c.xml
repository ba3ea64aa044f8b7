<root BTCPP_format="4">
  <!-- decoy: sub/a.xml's include of "c.xml" must not find this file -->
  <BehaviorTree ID="C">
    <Script code="@trail := @trail .. 'decoy'"/>
  </BehaviorTree>
</root>
