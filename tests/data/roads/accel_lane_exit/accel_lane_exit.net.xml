<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T12:34:49.766066+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="accel_lane_exit.nod.xml"/>
        <edge-files value="accel_lane_exit.edg.xml"/>
        <connection-files value="accel_lane_exit.con.xml"/>
    </input>

    <output>
        <output-file value="accel_lane_exit.net.xml"/>
    </output>

    <processing>
        <geometry.remove value="false"/>
        <geometry.avoid-overlap value="false"/>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="5"/>
        <junctions.internal-link-detail value="5"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" junctionLinkDetail="5" limitTurnSpeed="5.50" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,-75.00,1350.00,0.00" origBoundary="0.00,-75.00,1350.00,0.00" projParameter="!"/>

    <edge id=":J1_0" function="internal">
        <lane id=":J1_0_0" index="0" speed="25.01" length="3.00" width="3.50" shape="398.47,-8.83 401.47,-8.75"/>
    </edge>
    <edge id=":J1_1" function="internal">
        <lane id=":J1_1_0" index="0" speed="27.80" length="3.00" width="3.50" shape="398.47,-5.25 401.47,-5.25"/>
        <lane id=":J1_1_1" index="1" speed="27.80" length="3.00" width="3.50" shape="398.47,-1.75 401.47,-1.75"/>
    </edge>
    <edge id=":J2_0" function="internal">
        <lane id=":J2_0_0" index="0" speed="27.80" length="8.00" width="3.50" shape="646.00,-5.25 654.00,-5.25"/>
        <lane id=":J2_0_1" index="1" speed="27.80" length="8.00" width="3.50" shape="646.00,-1.75 654.00,-1.75"/>
    </edge>
    <edge id=":J3_0" function="internal">
        <lane id=":J3_0_0" index="0" speed="27.80" length="8.32" width="3.50" shape="896.00,-5.25 898.48,-5.80 900.00,-7.00 901.52,-8.20 904.00,-8.75"/>
        <lane id=":J3_0_1" index="1" speed="27.80" length="8.32" width="3.50" shape="896.00,-5.25 904.00,-5.25"/>
        <lane id=":J3_0_2" index="2" speed="27.80" length="8.32" width="3.50" shape="896.00,-1.75 904.00,-1.75"/>
    </edge>
    <edge id=":J4_0" function="internal">
        <lane id=":J4_0_0" index="0" speed="25.01" length="2.76" width="3.50" shape="1048.57,-8.75 1051.34,-8.82"/>
    </edge>
    <edge id=":J4_1" function="internal">
        <lane id=":J4_1_0" index="0" speed="27.80" length="3.03" width="3.50" shape="1048.57,-5.25 1051.51,-5.25"/>
        <lane id=":J4_1_1" index="1" speed="27.80" length="3.03" width="3.50" shape="1048.57,-1.75 1051.69,-1.75"/>
    </edge>

    <edge id="m0" from="n0" to="J1" priority="3" shape="0.00,0.00 400.00,0.00">
        <lane id="m0_0" index="0" speed="27.80" length="398.47" width="3.50" shape="0.00,-5.25 398.47,-5.25"/>
        <lane id="m0_1" index="1" speed="27.80" length="398.47" width="3.50" shape="0.00,-1.75 398.47,-1.75"/>
    </edge>
    <edge id="m1" from="J1" to="J2" priority="3" shape="400.00,0.00 650.00,0.00">
        <lane id="m1_0" index="0" speed="27.80" length="244.53" width="3.50" acceleration="1" shape="401.47,-8.75 646.00,-8.75"/>
        <lane id="m1_1" index="1" speed="27.80" length="244.53" width="3.50" shape="401.47,-5.25 646.00,-5.25"/>
        <lane id="m1_2" index="2" speed="27.80" length="244.53" width="3.50" shape="401.47,-1.75 646.00,-1.75"/>
    </edge>
    <edge id="m2" from="J2" to="J3" priority="3">
        <lane id="m2_0" index="0" speed="27.80" length="242.00" width="3.50" shape="654.00,-5.25 896.00,-5.25"/>
        <lane id="m2_1" index="1" speed="27.80" length="242.00" width="3.50" shape="654.00,-1.75 896.00,-1.75"/>
    </edge>
    <edge id="m3" from="J3" to="J4" priority="3" shape="900.00,0.00 1050.00,0.00">
        <lane id="m3_0" index="0" speed="27.80" length="144.57" width="3.50" shape="904.00,-8.75 1048.57,-8.75"/>
        <lane id="m3_1" index="1" speed="27.80" length="144.57" width="3.50" shape="904.00,-5.25 1048.57,-5.25"/>
        <lane id="m3_2" index="2" speed="27.80" length="144.57" width="3.50" shape="904.00,-1.75 1048.57,-1.75"/>
    </edge>
    <edge id="m4" from="J4" to="n5" priority="3" shape="1050.00,0.00 1350.00,0.00">
        <lane id="m4_0" index="0" speed="27.80" length="298.40" width="3.50" shape="1051.51,-5.25 1350.00,-5.25"/>
        <lane id="m4_1" index="1" speed="27.80" length="298.40" width="3.50" shape="1051.69,-1.75 1350.00,-1.75"/>
    </edge>
    <edge id="off" from="J4" to="x1" priority="1" shape="1050.00,-7.00 1090.00,-9.00 1150.00,-19.00 1260.00,-75.00">
        <lane id="off_0" index="0" speed="22.22" length="222.15" width="3.50" shape="1051.34,-8.82 1089.81,-10.74 1149.45,-20.68 1259.21,-76.56"/>
    </edge>
    <edge id="ramp" from="r0" to="J1" priority="1" shape="190.00,-70.00 300.00,-19.00 360.00,-9.00 400.00,-7.00">
        <lane id="ramp_0" index="0" speed="22.22" length="219.83" width="3.50" shape="190.74,-71.59 300.52,-20.69 360.19,-10.74 398.47,-8.83"/>
    </edge>

    <junction id="J1" type="priority" x="400.00" y="-3.50" incLanes="ramp_0 m0_0 m0_1" intLanes=":J1_0_0 :J1_1_0 :J1_1_1" shape="401.47,0.00 401.47,-10.50 398.47,-10.58 398.47,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2" type="priority" x="650.00" y="0.00" incLanes="m1_0 m1_1 m1_2" intLanes=":J2_0_0 :J2_0_1" shape="654.00,0.00 654.00,-7.00 650.96,-7.91 649.04,-9.59 647.81,-10.24 646.00,-10.50 646.00,0.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="J3" type="priority" x="900.00" y="0.00" incLanes="m2_0 m2_1" intLanes=":J3_0_0 :J3_0_1 :J3_0_2" shape="904.00,0.00 904.00,-10.50 900.96,-9.59 899.04,-7.91 897.81,-7.26 896.00,-7.00 896.00,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J4" type="priority" x="1050.00" y="-3.50" incLanes="m3_0 m3_1 m3_2" intLanes=":J4_0_0 :J4_1_0 :J4_1_1" shape="1051.78,0.00 1051.25,-10.57 1048.57,-10.50 1048.57,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="n0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-7.00"/>
    <junction id="n5" type="dead_end" x="1350.00" y="0.00" incLanes="m4_0 m4_1" intLanes="" shape="1350.00,-7.00 1350.00,0.00"/>
    <junction id="r0" type="dead_end" x="190.00" y="-70.00" incLanes="" intLanes="" shape="190.00,-70.00 191.47,-73.18"/>
    <junction id="x1" type="dead_end" x="1260.00" y="-75.00" incLanes="off_0" intLanes="" shape="1258.41,-78.12 1260.00,-75.00"/>

    <connection from="m0" to="m1" fromLane="0" toLane="1" via=":J1_1_0" dir="s" state="M"/>
    <connection from="m0" to="m1" fromLane="1" toLane="2" via=":J1_1_1" dir="s" state="M"/>
    <connection from="m1" to="m2" fromLane="1" toLane="0" via=":J2_0_0" dir="s" state="M"/>
    <connection from="m1" to="m2" fromLane="2" toLane="1" via=":J2_0_1" dir="s" state="M"/>
    <connection from="m2" to="m3" fromLane="0" toLane="0" via=":J3_0_0" dir="s" state="M"/>
    <connection from="m2" to="m3" fromLane="0" toLane="1" via=":J3_0_1" dir="s" state="M"/>
    <connection from="m2" to="m3" fromLane="1" toLane="2" via=":J3_0_2" dir="s" state="M"/>
    <connection from="m3" to="off" fromLane="0" toLane="0" via=":J4_0_0" dir="s" state="M"/>
    <connection from="m3" to="m4" fromLane="1" toLane="0" via=":J4_1_0" dir="s" state="M"/>
    <connection from="m3" to="m4" fromLane="2" toLane="1" via=":J4_1_1" dir="s" state="M"/>
    <connection from="ramp" to="m1" fromLane="0" toLane="0" via=":J1_0_0" dir="s" state="M"/>

    <connection from=":J1_0" to="m1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1" to="m1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_1" to="m1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_0" to="m2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_0" to="m2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J3_0" to="m3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0" to="m3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J3_0" to="m3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J4_0" to="off" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1" to="m4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1" to="m4" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
