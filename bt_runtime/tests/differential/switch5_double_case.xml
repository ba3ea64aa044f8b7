<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="v := 2.5"/><Switch5 variable="{v}" case_1="1" case_2="2.5" case_3="3" case_4="4" case_5="5"><TestAction name="c1" results="S"/><TestAction name="c2" results="S"/><TestAction name="c3" results="S"/><TestAction name="c4" results="S"/><TestAction name="c5" results="S"/><TestAction name="def" results="S"/></Switch5></Sequence>
  </BehaviorTree>
</root>
