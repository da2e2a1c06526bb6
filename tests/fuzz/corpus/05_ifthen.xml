<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><IfThenElse><ScriptCondition code="true"/><AlwaysSuccess/><AlwaysFailure/></IfThenElse><WhileDoElse><ScriptCondition code="false"/><AlwaysSuccess/><AlwaysSuccess/></WhileDoElse></Sequence>
  </BehaviorTree>
</root>
