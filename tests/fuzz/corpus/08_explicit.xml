<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Control ID="Sequence" name="s"><Action ID="AlwaysSuccess"/><Condition ID="ScriptCondition" code="1"/><Decorator ID="Inverter"><Action ID="AlwaysFailure"/></Decorator></Control>
  </BehaviorTree>
</root>
