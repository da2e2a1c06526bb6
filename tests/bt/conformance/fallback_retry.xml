<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Fallback>
      <RetryUntilSuccessful num_attempts="2">
        <Scripted name="grasp" statuses="FAILURE;RUNNING;FAILURE"/>
      </RetryUntilSuccessful>
      <Inverter>
        <Scripted name="check" statuses="FAILURE"/>
      </Inverter>
    </Fallback>
  </BehaviorTree>
</root>
