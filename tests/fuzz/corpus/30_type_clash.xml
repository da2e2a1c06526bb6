<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><SetBlackboard value="1" output_key="k"/><Repeat num_cycles="{k}"><Sleep msec="{k}"/></Repeat><Script code="k := 's'"/></Sequence>
  </BehaviorTree>
</root>
