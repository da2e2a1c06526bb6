<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <AlwaysSuccess/>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="Custom"><input_port name="x" type="int"/></Action>
  </TreeNodesModel>
</root>
