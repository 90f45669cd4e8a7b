<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T12:34:48.600379+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="polyline_corners.nod.xml"/>
        <edge-files value="polyline_corners.edg.xml"/>
    </input>

    <output>
        <output-file value="polyline_corners.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,658.51,132.68" origBoundary="0.00,0.00,658.51,132.68" projParameter="!"/>

    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" speed="16.67" length="1.23" width="3.50" shape="273.00,93.66 273.14,93.78 273.24,93.85 273.36,93.90 273.53,93.97"/>
        <lane id=":n1_0_1" index="1" speed="10.99" length="1.23" width="3.50" shape="270.75,96.35 271.17,96.69 271.48,96.90 271.82,97.07 272.33,97.26"/>
    </edge>

    <edge id="p1" from="n0" to="n1" priority="2" shape="0.00,0.00 100.00,0.00 193.97,34.20 270.57,98.48">
        <lane id="p1_0" index="0" speed="16.67" length="301.23" width="3.50" shape="0.00,-5.25 100.93,-5.25 196.64,29.58 273.00,93.66"/>
        <lane id="p1_1" index="1" speed="16.67" length="301.23" width="3.50" shape="0.00,-1.75 100.31,-1.75 194.86,32.66 270.75,96.35"/>
    </edge>
    <edge id="p2" from="n1" to="n2" priority="2" shape="270.57,98.48 364.54,132.68 464.54,132.68 558.51,98.48 658.51,98.48">
        <lane id="p2_0" index="0" speed="16.67" length="397.53" width="3.50" shape="273.53,93.97 365.47,127.43 463.61,127.43 557.58,93.23 658.51,93.23"/>
        <lane id="p2_1" index="1" speed="16.67" length="397.53" width="3.50" shape="272.33,97.26 364.85,130.93 464.23,130.93 558.20,96.73 658.51,96.73"/>
    </edge>

    <junction id="n0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,-0.00 0.00,-7.00"/>
    <junction id="n1" type="priority" x="270.57" y="98.48" incLanes="p1_0 p1_1" intLanes=":n1_0_0 :n1_0_1" shape="271.73,98.90 274.12,92.32 269.62,97.69 270.33,98.26 270.60,98.43 270.88,98.58 271.24,98.72">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n2" type="dead_end" x="658.51" y="98.48" incLanes="p2_0 p2_1" intLanes="" shape="658.51,91.48 658.51,98.48"/>

    <connection from="p1" to="p2" fromLane="0" toLane="0" via=":n1_0_0" dir="s" state="M"/>
    <connection from="p1" to="p2" fromLane="1" toLane="1" via=":n1_0_1" dir="s" state="M"/>

    <connection from=":n1_0" to="p2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_0" to="p2" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
