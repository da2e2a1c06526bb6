<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Parallel success_count="2" failure_count="2">
      <Scripted name="a" statuses="RUNNING;SUCCESS"/>
      <Scripted name="b" statuses="FAILURE"/>
      <Scripted name="c" statuses="RUNNING;RUNNING;SUCCESS"/>
    </Parallel>
  </BehaviorTree>
</root>
