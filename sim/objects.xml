<?xml version="1.0"?>
<!-- The object catalogue. One <Object> per object; sizes in mm, mass in kg, friction against the
     table (Coulomb), colour #rrggbb. Shapes: box (size_x_mm size_y_mm height_mm),
     regular_prism (sides radius_mm = circumradius, height_mm; a flat face toward +x),
     polygon_prism (vertices_mm="x,y;x,y;..." convex, re-centred on its centroid; height_mm),
     cylinder (radius_mm height_mm), sphere (radius_mm). Optional rolling_mm: rolling resistance
     (lever arm of the table's resisting torque), for objects that should not roll like a ball. -->
<Objects>
  <!-- The paper's simulated set (Table I). -->
  <Object name="cuboid"    shape="box"           size_x_mm="50" size_y_mm="50" height_mm="50" mass_kg="0.20" friction="0.40" colour="#c0392b"/>
  <Object name="hexagon"   shape="regular_prism" sides="6" radius_mm="30" height_mm="50"      mass_kg="0.25" friction="0.40" colour="#2e86c1"/>
  <Object name="octagon"   shape="regular_prism" sides="8" radius_mm="30" height_mm="50"      mass_kg="0.28" friction="0.40" colour="#27ae60"/>
  <!-- The paper's real set, modelled. -->
  <Object name="glass_jar" shape="cylinder"      radius_mm="35" height_mm="60"                mass_kg="0.45" friction="0.30" colour="#7fb3d5" material="glass"/>
  <Object name="apple"     shape="sphere"        radius_mm="38" rolling_mm="12"               mass_kg="0.20" friction="0.60" colour="#a93226"/>
  <Object name="can"       shape="cylinder"      radius_mm="33" height_mm="58"                mass_kg="0.40" friction="0.35" colour="#d4ac0d"/>
  <!-- Extras: a long box and an irregular convex prism (vertex list). -->
  <Object name="long_box"  shape="box"           size_x_mm="90" size_y_mm="45" height_mm="45" mass_kg="0.30" friction="0.45" colour="#8e44ad"/>
  <Object name="wedge"     shape="polygon_prism" vertices_mm="-35,-30;35,-30;20,30;-35,30" height_mm="45" mass_kg="0.25" friction="0.45" colour="#e67e22"/>
</Objects>
