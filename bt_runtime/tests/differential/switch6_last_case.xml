<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Switch6 variable="6" case_1="1" case_2="2" case_3="3" case_4="4" case_5="5" case_6="6"><TestAction name="c1" results="S"/><TestAction name="c2" results="S"/><TestAction name="c3" results="S"/><TestAction name="c4" results="S"/><TestAction name="c5" results="S"/><TestAction name="c6" results="S"/><TestAction name="def" results="F"/></Switch6>
  </BehaviorTree>
</root>
