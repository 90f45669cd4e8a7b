<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-25T13:14:46.063585+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="hw.nod.xml"/>
        <edge-files value="hw.edg.xml"/>
        <connection-files value="hw.con.xml"/>
    </input>

    <output>
        <output-file value="hw.net.xml"/>
    </output>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,200.00" convBoundary="0.00,0.00,3000.00,350.00" origBoundary="0.00,-200.00,3000.00,150.00" projParameter="!"/>

    <edge id=":B_0" function="internal">
        <lane id=":B_0_0" index="0" speed="10.28" length="3.71" shape="585.90,191.16 586.89,191.64 587.60,191.89 588.36,191.98 589.46,192.00"/>
    </edge>
    <edge id=":B_1" function="internal">
        <lane id=":B_1_0" index="0" speed="33.00" length="3.76" shape="585.70,195.20 589.46,195.20"/>
        <lane id=":B_1_1" index="1" speed="33.00" length="3.76" shape="585.70,198.40 589.46,198.40"/>
    </edge>
    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" speed="33.00" length="8.00" shape="896.00,195.20 904.00,195.20"/>
        <lane id=":C_0_1" index="1" speed="33.00" length="8.00" shape="896.00,198.40 904.00,198.40"/>
    </edge>
    <edge id=":D_0" function="internal">
        <lane id=":D_0_0" index="0" speed="33.00" length="8.27" shape="1296.00,195.20 1298.46,194.70 1300.00,193.60 1301.54,192.50 1304.00,192.00"/>
        <lane id=":D_0_1" index="1" speed="33.00" length="8.27" shape="1296.00,195.20 1304.00,195.20"/>
        <lane id=":D_0_2" index="2" speed="33.00" length="8.27" shape="1296.00,198.40 1304.00,198.40"/>
    </edge>
    <edge id=":E_0" function="internal">
        <lane id=":E_0_0" index="0" speed="6.57" length="7.51" shape="1595.98,192.00 1597.96,191.73 1599.52,190.94 1600.67,189.61 1601.41,187.76"/>
    </edge>
    <edge id=":E_1" function="internal">
        <lane id=":E_1_0" index="0" speed="30.00" length="8.74" shape="1595.98,195.20 1604.72,195.20"/>
        <lane id=":E_1_1" index="1" speed="30.00" length="8.74" shape="1595.98,198.40 1604.72,198.40"/>
    </edge>
    <edge id=":F_0" function="internal">
        <lane id=":F_0_0" index="0" speed="27.00" length="7.58" shape="1996.35,348.03 1998.59,348.24 2000.12,348.35 2001.66,348.39 2003.91,348.40"/>
    </edge>
    <edge id=":G_0" function="internal">
        <lane id=":G_0_0" index="0" speed="27.00" length="8.40" shape="2396.00,348.40 2398.46,347.90 2400.00,346.80 2401.54,345.70 2404.00,345.20"/>
        <lane id=":G_0_1" index="1" speed="27.00" length="8.40" shape="2396.00,348.40 2404.00,348.40"/>
    </edge>

    <edge id="a" from="A" to="B" priority="-1">
        <lane id="a_0" index="0" speed="33.00" length="585.70" shape="0.00,195.20 585.70,195.20"/>
        <lane id="a_1" index="1" speed="33.00" length="585.70" shape="0.00,198.40 585.70,198.40"/>
    </edge>
    <edge id="b" from="B" to="C" priority="-1">
        <lane id="b_0" index="0" speed="33.00" length="306.54" acceleration="1" shape="589.46,192.00 896.00,192.00"/>
        <lane id="b_1" index="1" speed="33.00" length="306.54" shape="589.46,195.20 896.00,195.20"/>
        <lane id="b_2" index="2" speed="33.00" length="306.54" shape="589.46,198.40 896.00,198.40"/>
    </edge>
    <edge id="c" from="C" to="D" priority="-1">
        <lane id="c_0" index="0" speed="33.00" length="392.00" shape="904.00,195.20 1296.00,195.20"/>
        <lane id="c_1" index="1" speed="33.00" length="392.00" shape="904.00,198.40 1296.00,198.40"/>
    </edge>
    <edge id="d" from="D" to="E" priority="-1">
        <lane id="d_0" index="0" speed="33.00" length="291.98" shape="1304.00,192.00 1595.98,192.00"/>
        <lane id="d_1" index="1" speed="33.00" length="291.98" shape="1304.00,195.20 1595.98,195.20"/>
        <lane id="d_2" index="2" speed="33.00" length="291.98" shape="1304.00,198.40 1595.98,198.40"/>
    </edge>
    <edge id="e" from="E" to="F" priority="-1" shape="1600.00,200.00 1750.00,200.00 1830.00,220.00 1880.00,260.00 1910.00,310.00 1950.00,345.00 2000.00,350.00">
        <lane id="e_0" index="0" speed="27.00" length="449.93" shape="1604.72,195.20 1750.59,195.20 1832.18,215.60 1883.67,256.79 1913.73,306.88 1952.01,340.38 1996.67,344.84"/>
        <lane id="e_1" index="1" speed="27.00" length="449.93" shape="1604.72,198.40 1750.20,198.40 1830.73,218.53 1881.22,258.93 1911.24,308.96 1950.67,343.46 1996.35,348.03"/>
    </edge>
    <edge id="f" from="F" to="G" priority="-1">
        <lane id="f_0" index="0" speed="27.00" length="392.09" shape="2003.91,348.40 2396.00,348.40"/>
    </edge>
    <edge id="g" from="G" to="H" priority="-1">
        <lane id="g_0" index="0" speed="27.00" length="596.00" shape="2404.00,345.20 3000.00,345.20"/>
        <lane id="g_1" index="1" speed="27.00" length="596.00" shape="2404.00,348.40 3000.00,348.40"/>
    </edge>
    <edge id="ramp_in" from="R1" to="B" priority="-1">
        <lane id="ramp_in_0" index="0" speed="22.00" length="318.84" shape="300.72,48.57 585.90,191.16"/>
    </edge>
    <edge id="ramp_out" from="E" to="X1" priority="-1">
        <lane id="ramp_out_0" index="0" speed="16.00" length="193.94" shape="1601.41,187.76 1648.45,-0.39"/>
    </edge>

    <junction id="A" type="dead_end" x="0.00" y="200.00" incLanes="" intLanes="" shape="0.00,200.00 0.00,193.60"/>
    <junction id="B" type="priority" x="600.00" y="200.00" incLanes="ramp_in_0 a_0 a_1" intLanes=":B_0_0 :B_1_0 :B_1_1" shape="589.46,200.00 589.46,190.40 588.36,190.37 587.98,190.31 587.61,190.19 587.18,190.01 586.61,189.73 585.18,192.59 586.14,193.15 586.32,193.35 586.31,193.49 586.10,193.57 585.70,193.60 585.70,200.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C" type="priority" x="900.00" y="200.00" incLanes="b_0 b_1 b_2" intLanes=":C_0_0 :C_0_1" shape="904.00,200.00 904.00,193.60 900.97,192.77 899.03,191.23 897.79,190.64 896.00,190.40 896.00,200.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="D" type="priority" x="1300.00" y="200.00" incLanes="c_0 c_1" intLanes=":D_0_0 :D_0_1 :D_0_2" shape="1304.00,200.00 1304.00,190.40 1300.97,191.23 1299.03,192.77 1297.79,193.36 1296.00,193.60 1296.00,200.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E" type="priority" x="1600.00" y="200.00" incLanes="d_0 d_1 d_2" intLanes=":E_0_0 :E_1_0 :E_1_1" shape="1604.72,200.00 1604.72,193.60 1603.14,192.99 1602.72,192.24 1602.55,191.18 1602.63,189.81 1602.96,188.15 1599.86,187.37 1599.09,189.05 1598.51,189.64 1597.80,190.06 1596.95,190.32 1595.98,190.40 1595.98,200.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="F" type="priority" x="2000.00" y="350.00" incLanes="e_0 e_1" intLanes=":F_0_0" shape="2003.91,350.00 2003.91,346.80 2001.19,345.97 2000.36,345.17 1999.53,344.35 1998.44,343.65 1996.82,343.25 1996.19,349.62 1999.04,349.89 2000.04,349.95 2001.05,349.99 2002.26,350.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="G" type="priority" x="2400.00" y="350.00" incLanes="f_0" intLanes=":G_0_0 :G_0_1" shape="2404.00,350.00 2404.00,343.60 2400.97,344.43 2399.03,345.97 2397.79,346.56 2396.00,346.80 2396.00,350.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="H" type="dead_end" x="3000.00" y="350.00" incLanes="g_0 g_1" intLanes="" shape="3000.00,343.60 3000.00,350.00"/>
    <junction id="R1" type="dead_end" x="300.00" y="50.00" incLanes="" intLanes="" shape="300.00,50.00 301.43,47.14"/>
    <junction id="X1" type="dead_end" x="1650.00" y="0.00" incLanes="ramp_out_0" intLanes="" shape="1646.90,-0.78 1650.00,0.00"/>

    <connection from="a" to="b" fromLane="0" toLane="1" via=":B_1_0" dir="s" state="M"/>
    <connection from="a" to="b" fromLane="1" toLane="2" via=":B_1_1" dir="s" state="M"/>
    <connection from="b" to="c" fromLane="1" toLane="0" via=":C_0_0" dir="s" state="M"/>
    <connection from="b" to="c" fromLane="2" toLane="1" via=":C_0_1" dir="s" state="M"/>
    <connection from="c" to="d" fromLane="0" toLane="0" via=":D_0_0" dir="s" state="M"/>
    <connection from="c" to="d" fromLane="0" toLane="1" via=":D_0_1" dir="s" state="M"/>
    <connection from="c" to="d" fromLane="1" toLane="2" via=":D_0_2" dir="s" state="M"/>
    <connection from="d" to="ramp_out" fromLane="0" toLane="0" via=":E_0_0" dir="r" state="M"/>
    <connection from="d" to="e" fromLane="1" toLane="0" via=":E_1_0" dir="s" state="M"/>
    <connection from="d" to="e" fromLane="2" toLane="1" via=":E_1_1" dir="s" state="M"/>
    <connection from="e" to="f" fromLane="1" toLane="0" via=":F_0_0" dir="s" state="M"/>
    <connection from="f" to="g" fromLane="0" toLane="0" via=":G_0_0" dir="s" state="M"/>
    <connection from="f" to="g" fromLane="0" toLane="1" via=":G_0_1" dir="s" state="M"/>
    <connection from="ramp_in" to="b" fromLane="0" toLane="0" via=":B_0_0" dir="s" state="M"/>

    <connection from=":B_0" to="b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B_1" to="b" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B_1" to="b" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C_0" to="c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_0" to="c" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D_0" to="d" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D_0" to="d" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D_0" to="d" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E_0" to="ramp_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E_1" to="e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E_1" to="e" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":F_0" to="f" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G_0" to="g" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G_0" to="g" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
