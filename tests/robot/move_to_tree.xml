<root BTCPP_format="4" main_tree_to_execute="Moves">
  <!-- Three straight moves for the end-to-end test against the fake MG400. -->
  <BehaviorTree ID="Moves">
    <Sequence>
      <MoveTo pose="320;10;140;0" speed_mm_s="100"/>
      <MoveTo pose="320;-10;140;10" speed_mm_s="50"/>
      <MoveTo pose="300;0;150;0" speed_mm_s="100"/>
    </Sequence>
  </BehaviorTree>
</root>
