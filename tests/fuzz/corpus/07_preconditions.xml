<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="n := 0"/><AlwaysSuccess _skipIf="n == 1" _onSuccess="n += 1" _post="m := n * 2"/><AlwaysFailure _successIf="n &gt; 0" _onFailure="n := -1"/><Scripted statuses="RUNNING;SUCCESS" _while="n &gt;= 0" _failureIf="false" _onHalted="h := true"/></Sequence>
  </BehaviorTree>
</root>
