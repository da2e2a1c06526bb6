<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <ReactiveSequence>
        <Scripted name="battery_ok" statuses="SUCCESS;SUCCESS;FAILURE"/>
        <Scripted name="move" statuses="RUNNING"/>
      </ReactiveSequence>
      <AlwaysSuccess name="never"/>
    </Sequence>
  </BehaviorTree>
</root>
