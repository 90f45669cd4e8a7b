<nodes>
  <node id="A" x="0" y="0"/>
  <node id="B" x="600" y="0"/>
  <node id="C" x="900" y="0"/>
  <node id="D" x="1300" y="0"/>
  <node id="E" x="1600" y="0"/>
  <node id="F" x="2000" y="150"/>
  <node id="G" x="2400" y="150"/>
  <node id="H" x="3000" y="150"/>
  <node id="R1" x="300" y="-150"/>
  <node id="X1" x="1650" y="-200"/>
</nodes>
