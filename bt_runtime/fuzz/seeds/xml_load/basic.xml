<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="n := 0"/>
      <SubTree ID="Sub" n="{n}"/>
      <ReactiveFallback>
        <ScriptCondition code="n &gt; 2"/>
        <Repeat num_cycles="2"><Script code="n += 1"/></Repeat>
      </ReactiveFallback>
      <Timeout msec="100"><Sleep msec="50"/></Timeout>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub">
    <Fallback>
      <AlwaysFailure _onFailure="n += 1"/>
      <Delay delay_msec="10"><AlwaysSuccess/></Delay>
    </Fallback>
  </BehaviorTree>
</root>
