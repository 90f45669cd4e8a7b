<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T18:56:30.692768+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="straight.nod.xml"/>
        <edge-files value="straight.edg.xml"/>
    </input>

    <output>
        <precision value="6"/>
        <output-file value="straight.net.xml"/>
        <output.street-names value="true"/>
    </output>

    <processing>
        <geometry.remove value="false"/>
        <geometry.min-dist value="-1"/>
        <geometry.avoid-overlap value="false"/>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-internal-links value="false"/>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="5"/>
        <junctions.internal-link-detail value="5"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" junctionLinkDetail="5" limitTurnSpeed="5.500000" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.000000,0.000000" convBoundary="100.000000,100.000000,2700.000000,100.000000" origBoundary="100.000000,100.000000,2700.000000,100.000000" projParameter="!"/>

    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" speed="27.780000" length="0.100000" width="4.000000" shape="620.000000,98.000000 620.000000,98.000000"/>
        <lane id=":n1_0_1" index="1" speed="27.780000" length="0.100000" width="4.000000" shape="620.000000,102.000000 620.000000,102.000000"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" speed="27.780000" length="0.100000" width="4.000000" shape="1140.000000,98.000000 1140.000000,98.000000"/>
        <lane id=":n2_0_1" index="1" speed="27.780000" length="0.100000" width="4.000000" shape="1140.000000,102.000000 1140.000000,102.000000"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" speed="27.780000" length="0.100000" width="4.000000" shape="1660.000000,98.000000 1660.000000,98.000000"/>
        <lane id=":n3_0_1" index="1" speed="27.780000" length="0.100000" width="4.000000" shape="1660.000000,102.000000 1660.000000,102.000000"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" speed="27.780000" length="0.100000" width="4.000000" shape="2180.000000,98.000000 2180.000000,98.000000"/>
        <lane id=":n4_0_1" index="1" speed="27.780000" length="0.100000" width="4.000000" shape="2180.000000,102.000000 2180.000000,102.000000"/>
    </edge>

    <edge id="s1" from="n0" to="n1" name="straight s1" priority="1" spreadType="center">
        <lane id="s1_0" index="0" speed="27.780000" length="520.000000" width="4.000000" shape="100.000000,98.000000 620.000000,98.000000"/>
        <lane id="s1_1" index="1" speed="27.780000" length="520.000000" width="4.000000" shape="100.000000,102.000000 620.000000,102.000000"/>
    </edge>
    <edge id="s2" from="n1" to="n2" name="straight s2" priority="1" spreadType="center">
        <lane id="s2_0" index="0" speed="27.780000" length="520.000000" width="4.000000" shape="620.000000,98.000000 1140.000000,98.000000"/>
        <lane id="s2_1" index="1" speed="27.780000" length="520.000000" width="4.000000" shape="620.000000,102.000000 1140.000000,102.000000"/>
    </edge>
    <edge id="s3" from="n2" to="n3" name="straight s3" priority="1" spreadType="center">
        <lane id="s3_0" index="0" speed="27.780000" length="520.000000" width="4.000000" shape="1140.000000,98.000000 1660.000000,98.000000"/>
        <lane id="s3_1" index="1" speed="27.780000" length="520.000000" width="4.000000" shape="1140.000000,102.000000 1660.000000,102.000000"/>
    </edge>
    <edge id="s4" from="n3" to="n4" name="straight s4" priority="1" spreadType="center">
        <lane id="s4_0" index="0" speed="27.780000" length="520.000000" width="4.000000" shape="1660.000000,98.000000 2180.000000,98.000000"/>
        <lane id="s4_1" index="1" speed="27.780000" length="520.000000" width="4.000000" shape="1660.000000,102.000000 2180.000000,102.000000"/>
    </edge>
    <edge id="s5" from="n4" to="n5" name="straight s5" priority="1" spreadType="center">
        <lane id="s5_0" index="0" speed="27.780000" length="520.000000" width="4.000000" shape="2180.000000,98.000000 2700.000000,98.000000"/>
        <lane id="s5_1" index="1" speed="27.780000" length="520.000000" width="4.000000" shape="2180.000000,102.000000 2700.000000,102.000000"/>
    </edge>

    <junction id="n0" type="dead_end" x="100.000000" y="100.000000" incLanes="" intLanes="" shape="100.000000,104.000000 100.000000,96.000000"/>
    <junction id="n1" type="priority" x="620.000000" y="100.000000" incLanes="s1_0 s1_1" intLanes=":n1_0_0 :n1_0_1" shape="620.000000,104.000000 620.000000,96.000000 620.000000,104.000000">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n2" type="priority" x="1140.000000" y="100.000000" incLanes="s2_0 s2_1" intLanes=":n2_0_0 :n2_0_1" shape="1140.000000,104.000000 1140.000000,96.000000 1140.000000,104.000000">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n3" type="priority" x="1660.000000" y="100.000000" incLanes="s3_0 s3_1" intLanes=":n3_0_0 :n3_0_1" shape="1660.000000,104.000000 1660.000000,96.000000 1660.000000,104.000000">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n4" type="priority" x="2180.000000" y="100.000000" incLanes="s4_0 s4_1" intLanes=":n4_0_0 :n4_0_1" shape="2180.000000,104.000000 2180.000000,96.000000 2180.000000,104.000000">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n5" type="dead_end" x="2700.000000" y="100.000000" incLanes="s5_0 s5_1" intLanes="" shape="2700.000000,96.000000 2700.000000,104.000000"/>

    <connection from="s1" to="s2" fromLane="0" toLane="0" via=":n1_0_0" dir="s" state="M"/>
    <connection from="s1" to="s2" fromLane="1" toLane="1" via=":n1_0_1" dir="s" state="M"/>
    <connection from="s2" to="s3" fromLane="0" toLane="0" via=":n2_0_0" dir="s" state="M"/>
    <connection from="s2" to="s3" fromLane="1" toLane="1" via=":n2_0_1" dir="s" state="M"/>
    <connection from="s3" to="s4" fromLane="0" toLane="0" via=":n3_0_0" dir="s" state="M"/>
    <connection from="s3" to="s4" fromLane="1" toLane="1" via=":n3_0_1" dir="s" state="M"/>
    <connection from="s4" to="s5" fromLane="0" toLane="0" via=":n4_0_0" dir="s" state="M"/>
    <connection from="s4" to="s5" fromLane="1" toLane="1" via=":n4_0_1" dir="s" state="M"/>

    <connection from=":n1_0" to="s2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_0" to="s2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_0" to="s3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_0" to="s3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n3_0" to="s4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_0" to="s4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n4_0" to="s5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_0" to="s5" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
