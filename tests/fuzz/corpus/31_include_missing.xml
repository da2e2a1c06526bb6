<root BTCPP_format="4" main_tree_to_execute="Main">
  <include path="does_not_exist.xml"/>
  <BehaviorTree ID="Main">
    <SubTree ID="Other"/>
  </BehaviorTree>
</root>
