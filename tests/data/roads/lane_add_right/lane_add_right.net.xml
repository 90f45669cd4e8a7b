<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T12:34:48.029519+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="lane_add_right.nod.xml"/>
        <edge-files value="lane_add_right.edg.xml"/>
        <connection-files value="lane_add_right.con.xml"/>
    </input>

    <output>
        <output-file value="lane_add_right.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1100.00,0.00" origBoundary="0.00,0.00,1100.00,0.00" projParameter="!"/>

    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" speed="27.80" length="8.32" width="3.50" shape="396.00,-5.25 398.48,-5.80 400.00,-7.00 401.52,-8.20 404.00,-8.75"/>
        <lane id=":n1_0_1" index="1" speed="27.80" length="8.32" width="3.50" shape="396.00,-5.25 404.00,-5.25"/>
        <lane id=":n1_0_2" index="2" speed="27.80" length="8.32" width="3.50" shape="396.00,-1.75 404.00,-1.75"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" speed="27.80" length="8.32" width="3.50" shape="696.00,-8.75 698.48,-8.20 700.00,-7.00 701.52,-5.80 704.00,-5.25"/>
        <lane id=":n2_0_1" index="1" speed="27.80" length="8.32" width="3.50" shape="696.00,-5.25 704.00,-5.25"/>
        <lane id=":n2_0_2" index="2" speed="27.80" length="8.32" width="3.50" shape="696.00,-1.75 704.00,-1.75"/>
    </edge>

    <edge id="a" from="n0" to="n1" priority="2">
        <lane id="a_0" index="0" speed="27.80" length="396.00" width="3.50" shape="0.00,-5.25 396.00,-5.25"/>
        <lane id="a_1" index="1" speed="27.80" length="396.00" width="3.50" shape="0.00,-1.75 396.00,-1.75"/>
    </edge>
    <edge id="b" from="n1" to="n2" priority="2">
        <lane id="b_0" index="0" speed="27.80" length="292.00" width="3.50" shape="404.00,-8.75 696.00,-8.75"/>
        <lane id="b_1" index="1" speed="27.80" length="292.00" width="3.50" shape="404.00,-5.25 696.00,-5.25"/>
        <lane id="b_2" index="2" speed="27.80" length="292.00" width="3.50" shape="404.00,-1.75 696.00,-1.75"/>
    </edge>
    <edge id="c" from="n2" to="n3" priority="2">
        <lane id="c_0" index="0" speed="27.80" length="396.00" width="3.50" shape="704.00,-5.25 1100.00,-5.25"/>
        <lane id="c_1" index="1" speed="27.80" length="396.00" width="3.50" shape="704.00,-1.75 1100.00,-1.75"/>
    </edge>

    <junction id="n0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-7.00"/>
    <junction id="n1" type="priority" x="400.00" y="0.00" incLanes="a_0 a_1" intLanes=":n1_0_0 :n1_0_1 :n1_0_2" shape="404.00,0.00 404.00,-10.50 400.96,-9.59 399.04,-7.91 397.81,-7.26 396.00,-7.00 396.00,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="n2" type="zipper" x="700.00" y="0.00" incLanes="b_0 b_1 b_2" intLanes=":n2_0_0 :n2_0_1 :n2_0_2" shape="704.00,0.00 704.00,-7.00 700.96,-7.91 699.04,-9.59 697.81,-10.24 696.00,-10.50 696.00,0.00">
        <request index="0" response="010" foes="010" cont="0"/>
        <request index="1" response="001" foes="001" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="n3" type="dead_end" x="1100.00" y="0.00" incLanes="c_0 c_1" intLanes="" shape="1100.00,-7.00 1100.00,0.00"/>

    <connection from="a" to="b" fromLane="0" toLane="0" via=":n1_0_0" dir="s" state="M"/>
    <connection from="a" to="b" fromLane="0" toLane="1" via=":n1_0_1" dir="s" state="M"/>
    <connection from="a" to="b" fromLane="1" toLane="2" via=":n1_0_2" dir="s" state="M"/>
    <connection from="b" to="c" fromLane="0" toLane="0" via=":n2_0_0" dir="s" state="Z"/>
    <connection from="b" to="c" fromLane="1" toLane="0" via=":n2_0_1" dir="s" state="Z"/>
    <connection from="b" to="c" fromLane="2" toLane="1" keepClear="0" via=":n2_0_2" dir="s" state="M"/>

    <connection from=":n1_0" to="b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_0" to="b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n1_0" to="b" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":n2_0" to="c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_0" to="c" fromLane="1" toLane="0" dir="s" state="M"/>
    <connection from=":n2_0" to="c" fromLane="2" toLane="1" dir="s" state="M"/>

</net>
