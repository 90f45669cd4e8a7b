<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T12:34:48.316491+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="lane_drop_left.nod.xml"/>
        <edge-files value="lane_drop_left.edg.xml"/>
        <connection-files value="lane_drop_left.con.xml"/>
    </input>

    <output>
        <output-file value="lane_drop_left.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,-3.50,900.00,0.00" origBoundary="0.00,-3.50,900.00,0.00" projParameter="!"/>

    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" speed="27.80" length="8.32" width="3.50" shape="396.00,-8.75 404.00,-8.75"/>
        <lane id=":n1_0_1" index="1" speed="27.80" length="8.32" width="3.50" shape="396.00,-5.25 404.00,-5.25"/>
        <lane id=":n1_0_2" index="2" speed="27.80" length="8.32" width="3.50" shape="396.00,-1.75 398.48,-2.30 400.00,-3.50 401.52,-4.70 404.00,-5.25"/>
    </edge>

    <edge id="a" from="n0" to="n1" priority="2" shape="0.00,0.00 400.00,0.00">
        <lane id="a_0" index="0" speed="27.80" length="396.00" width="3.50" shape="0.00,-8.75 396.00,-8.75"/>
        <lane id="a_1" index="1" speed="27.80" length="396.00" width="3.50" shape="0.00,-5.25 396.00,-5.25"/>
        <lane id="a_2" index="2" speed="27.80" length="396.00" width="3.50" shape="0.00,-1.75 396.00,-1.75"/>
    </edge>
    <edge id="b" from="n1" to="n2" priority="2" shape="400.00,-3.50 900.00,-3.50">
        <lane id="b_0" index="0" speed="27.80" length="496.00" width="3.50" shape="404.00,-8.75 900.00,-8.75"/>
        <lane id="b_1" index="1" speed="27.80" length="496.00" width="3.50" shape="404.00,-5.25 900.00,-5.25"/>
    </edge>

    <junction id="n0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-10.50"/>
    <junction id="n1" type="zipper" x="400.00" y="-1.75" incLanes="a_0 a_1 a_2" intLanes=":n1_0_0 :n1_0_1 :n1_0_2" shape="404.00,-3.50 404.00,-10.50 396.00,-10.50 396.00,0.00 399.04,-0.91 400.96,-2.59 402.19,-3.24">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="010" foes="010" cont="0"/>
    </junction>
    <junction id="n2" type="dead_end" x="900.00" y="-3.50" incLanes="b_0 b_1" intLanes="" shape="900.00,-10.50 900.00,-3.50"/>

    <connection from="a" to="b" fromLane="0" toLane="0" via=":n1_0_0" dir="s" state="M"/>
    <connection from="a" to="b" fromLane="1" toLane="1" via=":n1_0_1" dir="s" state="Z"/>
    <connection from="a" to="b" fromLane="2" toLane="1" via=":n1_0_2" dir="s" state="Z"/>

    <connection from=":n1_0" to="b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_0" to="b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n1_0" to="b" fromLane="2" toLane="1" dir="s" state="M"/>

</net>
