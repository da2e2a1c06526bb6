<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Script code="a := 0x1F; b := 2.5e1; c := 'txt' .. a; d := a &gt; 3 ? -a : ~a; e := (a | 2) ^ 1 &amp; 7; a *= 2; a /= 4; f := !true || false &amp;&amp; 1 &lt;= 2 &lt; 3 != 0"/>
  </BehaviorTree>
</root>
