<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14 23:58:03 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="overpass.nod.xml"/>
        <edge-files value="overpass.edg.xml"/>
    </input>

    <output>
        <output-file value="overpass.net.xml"/>
        <output.original-names value="false"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,-169.56,299.98,80.40" origBoundary="0.00,-169.56,299.98,80.40" projParameter="!"/>

    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" speed="16.67" length="0.10" width="3.50" shape="125.00,-1.75 125.00,-1.75"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" speed="16.67" length="0.30" width="3.50" shape="249.85,-1.75 250.15,-1.75"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" speed="16.67" length="0.10" width="3.50" shape="289.52,69.92 289.46,69.98"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" speed="16.67" length="0.30" width="3.50" shape="217.81,30.59 217.81,30.29"/>
    </edge>

    <edge id="e1" from="n0" to="n1" priority="-1" shape="0.00,0.00 20.00,0.00 40.00,0.00 60.00,0.00 80.00,0.00 100.00,0.00 120.00,0.00 125.00,0.00">
        <lane id="e1_0" index="0" speed="16.67" length="125.00" width="3.50" shape="0.00,-1.75 20.00,-1.75 40.00,-1.75 60.00,-1.75 80.00,-1.75 100.00,-1.75 120.00,-1.75 125.00,-1.75"/>
    </edge>
    <edge id="e2" from="n1" to="n2" priority="-1" shape="125.00,0.00 145.00,0.00 165.00,0.00 185.00,0.00 205.00,0.00 225.00,0.00 245.00,0.00 247.88,0.00 250.00,0.00">
        <lane id="e2_0" index="0" speed="16.67" length="124.85" width="3.50" shape="125.00,-1.75 145.00,-1.75 165.00,-1.75 185.00,-1.75 205.00,-1.75 225.00,-1.75 245.00,-1.75 247.88,-1.75 249.85,-1.75"/>
    </edge>
    <edge id="e3" from="n2" to="n3" priority="-1" shape="250.00,0.00 254.28,0.02 258.06,0.11 261.32,0.30 264.25,0.60 266.93,1.02 269.40,1.54 271.84,2.21 274.23,3.04 276.56,4.01 278.83,5.14 281.02,6.40 283.13,7.80 285.14,9.32 287.06,10.98 288.87,12.75 290.56,14.63 292.13,16.61 293.57,18.69 294.87,20.86 296.04,23.10 297.06,25.42 297.93,27.79 298.66,30.21 299.22,32.68 299.63,35.17 299.89,37.69 299.98,40.22 299.91,42.75 299.68,45.27 299.30,47.77 298.75,50.24 298.06,52.67 297.21,55.05 296.21,57.38 295.06,59.63 293.78,61.81 292.36,63.90 290.81,65.90 289.14,67.80 288.26,68.70">
        <lane id="e3_0" index="0" speed="16.67" length="108.18" width="3.50" shape="250.15,-1.75 254.30,-1.73 258.13,-1.64 261.46,-1.44 264.47,-1.13 267.24,-0.70 269.81,-0.16 272.36,0.54 274.85,1.40 277.29,2.42 279.66,3.59 281.94,4.91 284.14,6.37 286.25,7.96 288.25,9.69 290.13,11.54 291.90,13.50 293.53,15.57 295.04,17.74 296.40,20.00 297.62,22.35 298.68,24.76 299.60,27.24 300.35,29.77 300.94,32.34 301.37,34.95 301.63,37.57 301.73,40.21 301.66,42.85 301.42,45.48 301.02,48.09 300.45,50.67 299.72,53.21 298.84,55.69 297.79,58.12 296.60,60.47 295.26,62.75 293.78,64.93 292.16,67.02 290.43,68.98 289.52,69.92"/>
    </edge>
    <edge id="e4" from="n3" to="n4" priority="-1" shape="288.26,68.70 286.42,70.43 284.47,72.04 282.42,73.53 280.28,74.88 278.06,76.09 275.77,77.17 273.42,78.09 271.01,78.86 268.56,79.48 266.07,79.95 263.56,80.25 261.04,80.40 258.51,80.39 255.98,80.22 253.48,79.88 251.00,79.39 248.55,78.75 246.15,77.95 243.81,77.00 241.53,75.90 239.32,74.67 237.20,73.29 235.16,71.79 233.23,70.16 231.40,68.41 229.69,66.54 228.10,64.58 226.64,62.51 225.31,60.36 224.12,58.13 223.07,55.83 222.17,53.47 221.42,51.05 220.82,48.59 220.36,46.02 220.00,43.22 219.75,40.12 219.61,36.58 219.56,32.17 219.56,30.44">
        <lane id="e4_0" index="0" speed="16.67" length="108.15" width="3.50" shape="289.46,69.98 287.58,71.74 285.54,73.43 283.40,74.98 281.17,76.39 278.86,77.66 276.47,78.77 274.01,79.74 271.49,80.55 268.93,81.20 266.34,81.68 263.72,82.00 261.08,82.15 258.44,82.14 255.81,81.96 253.19,81.61 250.60,81.10 248.05,80.43 245.54,79.59 243.10,78.60 240.72,77.46 238.41,76.17 236.20,74.73 234.08,73.16 232.06,71.46 230.15,69.63 228.37,67.69 226.71,65.63 225.18,63.48 223.79,61.24 222.55,58.91 221.45,56.50 220.51,54.04 219.73,51.52 219.11,48.95 218.63,46.28 218.26,43.40 218.01,40.23 217.86,36.62 217.82,32.18 217.81,30.59"/>
    </edge>
    <edge id="e5" from="n4" to="n5" priority="-1" shape="219.56,30.44 219.56,13.57 219.56,-6.43 219.56,-26.43 219.56,-46.43 219.56,-66.43 219.56,-86.43 219.56,-106.43 219.56,-126.43 219.56,-146.43 219.56,-169.56">
        <lane id="e5_0" index="0" speed="16.67" length="199.85" width="3.50" shape="217.81,30.29 217.81,13.57 217.81,-6.43 217.81,-26.43 217.81,-46.43 217.81,-66.43 217.81,-86.43 217.81,-106.43 217.81,-126.43 217.81,-146.43 217.81,-169.56"/>
    </edge>

    <junction id="n0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-3.50"/>
    <junction id="n1" type="priority" x="125.00" y="0.00" incLanes="e1_0" intLanes=":n1_0_0" shape="125.00,0.00 125.00,-3.50 125.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n2" type="priority" x="250.00" y="0.00" incLanes="e2_0" intLanes=":n2_0_0" shape="250.15,0.00 250.16,-3.50 249.85,-3.50 249.85,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n3" type="priority" x="288.26" y="68.70" incLanes="e3_0" intLanes=":n3_0_0" shape="290.81,71.10 288.30,68.66 288.22,68.74 290.62,71.29">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n4" type="priority" x="219.56" y="30.44" incLanes="e4_0" intLanes=":n4_0_0" shape="216.06,30.59 219.56,30.58 219.56,30.29 216.06,30.29">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n5" type="dead_end" x="219.56" y="-169.56" incLanes="e5_0" intLanes="" shape="216.06,-169.56 219.56,-169.56"/>

    <connection from="e1" to="e2" fromLane="0" toLane="0" via=":n1_0_0" dir="s" state="M"/>
    <connection from="e2" to="e3" fromLane="0" toLane="0" via=":n2_0_0" dir="s" state="M"/>
    <connection from="e3" to="e4" fromLane="0" toLane="0" via=":n3_0_0" dir="s" state="M"/>
    <connection from="e4" to="e5" fromLane="0" toLane="0" via=":n4_0_0" dir="s" state="M"/>

    <connection from=":n1_0" to="e2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_0" to="e3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_0" to="e4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_0" to="e5" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
