<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-25T01:43:27.983142+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="priority_cross.nod.xml"/>
        <edge-files value="priority_cross.edg.xml"/>
        <connection-files value="priority_cross.con.xml"/>
    </input>

    <output>
        <output-file value="priority_cross.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-340.00,-300.00,200.00,200.00" origBoundary="-340.00,-300.00,200.00,200.00" projParameter="!"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" speed="13.89" length="11.50" width="3.50" shape="1.75,-7.50 1.75,4.00"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" speed="13.89" length="11.50" width="3.50" shape="-4.00,-1.75 7.50,-1.75"/>
    </edge>

    <edge id="CE" from="C" to="E" priority="1">
        <lane id="CE_0" index="0" speed="13.89" length="192.50" width="3.50" shape="7.50,-1.75 200.00,-1.75"/>
    </edge>
    <edge id="CN" from="C" to="N" priority="3">
        <lane id="CN_0" index="0" speed="13.89" length="196.00" width="3.50" shape="1.75,4.00 1.75,200.00"/>
    </edge>
    <edge id="SC" from="S" to="C" priority="3">
        <lane id="SC_0" index="0" speed="13.89" length="292.50" width="3.50" shape="1.75,-300.00 1.75,-7.50"/>
    </edge>
    <edge id="WC" from="W" to="C" priority="1">
        <lane id="WC_0" index="0" speed="13.89" length="336.00" width="3.50" shape="-340.00,-1.75 -4.00,-1.75"/>
    </edge>

    <junction id="C" type="priority" x="0.00" y="0.00" incLanes="SC_0 WC_0" intLanes=":C_0_0 :C_1_0" shape="0.00,4.00 3.50,4.00 3.94,1.78 4.50,1.00 5.28,0.44 6.28,0.11 7.50,0.00 7.50,-3.50 5.28,-3.94 4.50,-4.50 3.94,-5.28 3.61,-6.28 3.50,-7.50 0.00,-7.50 -0.44,-5.28 -1.00,-4.50 -1.78,-3.94 -2.78,-3.61 -4.00,-3.50 -4.00,0.00 -1.78,0.44 -1.00,1.00 -0.44,1.78 -0.11,2.78">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="E" type="dead_end" x="200.00" y="0.00" incLanes="CE_0" intLanes="" shape="200.00,-3.50 200.00,0.00"/>
    <junction id="N" type="dead_end" x="0.00" y="200.00" incLanes="CN_0" intLanes="" shape="3.50,200.00 0.00,200.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-300.00" incLanes="" intLanes="" shape="0.00,-300.00 3.50,-300.00"/>
    <junction id="W" type="dead_end" x="-340.00" y="0.00" incLanes="" intLanes="" shape="-340.00,0.00 -340.00,-3.50"/>

    <connection from="SC" to="CN" fromLane="0" toLane="0" via=":C_0_0" dir="s" state="M"/>
    <connection from="WC" to="CE" fromLane="0" toLane="0" via=":C_1_0" dir="s" state="m"/>

    <connection from=":C_0" to="CN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_1" to="CE" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
