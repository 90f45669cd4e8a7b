<connections>
  <connection from="a" to="b" fromLane="0" toLane="1"/>
  <connection from="a" to="b" fromLane="1" toLane="2"/>
  <connection from="ramp_in" to="b" fromLane="0" toLane="0"/>
  <connection from="d" to="ramp_out" fromLane="0" toLane="0"/>
  <connection from="d" to="e" fromLane="1" toLane="0"/>
  <connection from="d" to="e" fromLane="2" toLane="1"/>
</connections>
