<routes>
  <vType id="car" sigma="0.5"/>
  <route id="main" edges="a b c d e f g"/>
  <route id="onramp" edges="ramp_in b c d e f g"/>
  <route id="exit" edges="a b c d ramp_out"/>
  <route id="onexit" edges="ramp_in b c d ramp_out"/>
  <flow id="fmain" type="car" route="main" begin="0" end="300" period="3" departLane="random" departSpeed="max"/>
  <flow id="fexit" type="car" route="exit" begin="0" end="300" period="6" departLane="random" departSpeed="max"/>
  <flow id="fon" type="car" route="onramp" begin="0" end="300" period="7" departSpeed="max"/>
  <flow id="fonexit" type="car" route="onexit" begin="0" end="300" period="12" departSpeed="max"/>
  <vehicle id="egoL" type="car" route="main" depart="20" departLane="1" departSpeed="max"/>
</routes>
