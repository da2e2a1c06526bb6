<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Parallel success_count="2" failure_count="1"><Scripted statuses="RUNNING;SUCCESS"/><AlwaysSuccess/><ParallelAll max_failures="1"><AlwaysFailure/></ParallelAll></Parallel>
  </BehaviorTree>
</root>
