<?xml version="1.0" encoding="UTF-8"?>

<!-- skyroad native-traffic fixture: netconvert 1.15 from plain nodes and edges (see tests/native-traffic/README.md). -->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,3000.00,400.00" origBoundary="0.00,0.00,3000.00,400.00" projParameter="!"/>

    <edge id=":b1_0" function="internal">
        <lane id=":b1_0_0" index="0" speed="15.00" length="0.10" shape="1000.00,198.40 1000.00,198.40"/>
    </edge>

    <edge id="fast" from="b0" to="b1" priority="-1">
        <lane id="fast_0" index="0" speed="20.00" length="1000.00" shape="0.00,198.40 1000.00,198.40"/>
    </edge>
    <edge id="long" from="a0" to="a1" priority="-1">
        <lane id="long_0" index="0" speed="20.00" length="3000.00" shape="0.00,-1.60 3000.00,-1.60"/>
    </edge>
    <edge id="slow" from="b1" to="b2" priority="-1">
        <lane id="slow_0" index="0" speed="10.00" length="2000.00" shape="1000.00,198.40 3000.00,198.40"/>
    </edge>
    <edge id="twolane" from="c0" to="c1" priority="-1">
        <lane id="twolane_0" index="0" speed="30.00" length="2000.00" shape="0.00,395.20 2000.00,395.20"/>
        <lane id="twolane_1" index="1" speed="30.00" length="2000.00" shape="0.00,398.40 2000.00,398.40"/>
    </edge>

    <junction id="a0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-3.20"/>
    <junction id="a1" type="dead_end" x="3000.00" y="0.00" incLanes="long_0" intLanes="" shape="3000.00,-3.20 3000.00,0.00"/>
    <junction id="b0" type="dead_end" x="0.00" y="200.00" incLanes="" intLanes="" shape="0.00,200.00 0.00,196.80"/>
    <junction id="b1" type="priority" x="1000.00" y="200.00" incLanes="fast_0" intLanes=":b1_0_0" shape="1000.00,200.00 1000.00,196.80 1000.00,200.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="b2" type="dead_end" x="3000.00" y="200.00" incLanes="slow_0" intLanes="" shape="3000.00,196.80 3000.00,200.00"/>
    <junction id="c0" type="dead_end" x="0.00" y="400.00" incLanes="" intLanes="" shape="0.00,400.00 0.00,393.60"/>
    <junction id="c1" type="dead_end" x="2000.00" y="400.00" incLanes="twolane_0 twolane_1" intLanes="" shape="2000.00,393.60 2000.00,400.00"/>

    <connection from="fast" to="slow" fromLane="0" toLane="0" via=":b1_0_0" dir="s" state="M"/>

    <connection from=":b1_0" to="slow" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
