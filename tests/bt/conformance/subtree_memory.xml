<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <RetryUntilSuccessful num_attempts="3">
      <SequenceWithMemory>
        <SubTree ID="Push" name="first" steps="2"/>
        <Scripted name="check" statuses="FAILURE;SUCCESS"/>
      </SequenceWithMemory>
    </RetryUntilSuccessful>
  </BehaviorTree>
  <BehaviorTree ID="Push">
    <Repeat num_cycles="{steps}">
      <Scripted name="step" statuses="RUNNING;SUCCESS"/>
    </Repeat>
  </BehaviorTree>
</root>
