<edges>
  <edge id="a" from="A" to="B" numLanes="2" speed="33"/>
  <edge id="ramp_in" from="R1" to="B" numLanes="1" speed="22"/>
  <edge id="b" from="B" to="C" numLanes="3" speed="33"/>
  <edge id="c" from="C" to="D" numLanes="2" speed="33"/>
  <edge id="d" from="D" to="E" numLanes="3" speed="33"/>
  <edge id="ramp_out" from="E" to="X1" numLanes="1" speed="16"/>
  <edge id="e" from="E" to="F" numLanes="2" speed="27" shape="1600,0 1750,0 1830,20 1880,60 1910,110 1950,145 2000,150"/>
  <edge id="f" from="F" to="G" numLanes="1" speed="27"/>
  <edge id="g" from="G" to="H" numLanes="2" speed="27"/>
</edges>
