<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Repeat num_cycle="3"><AlwaysSuccess/></Repeat>
  </BehaviorTree>
</root>
