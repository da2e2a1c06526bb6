<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Fallback><ReactiveSequence><ScriptCondition code="x &lt; 3"/><Scripted statuses="RUNNING;SUCCESS"/></ReactiveSequence><ReactiveFallback><AlwaysFailure/><AlwaysSuccess/></ReactiveFallback><SequenceWithMemory><AlwaysSuccess/></SequenceWithMemory></Fallback>
  </BehaviorTree>
</root>
