<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16 14:37:41 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <osm-files value="city_c.osm"/>
    </input>

    <output>
        <output-file value="city_c.net.xml"/>
        <output.original-names value="false"/>
    </output>

    <projection>
        <proj.utm value="true"/>
    </projection>

    <processing>
        <geometry.remove value="true"/>
        <roundabouts.guess value="true"/>
    </processing>

    <tls_building>
        <tls.guess-signals value="true"/>
    </tls_building>

    <ramp_guessing>
        <ramps.guess value="true"/>
    </ramp_guessing>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.join value="true"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-684404.05,-4930026.69" convBoundary="0.00,0.00,527.29,512.77" origBoundary="11.319693,44.499870,11.326343,44.504523" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.bridleway" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.bus_guideway" priority="1" numLanes="1" speed="27.78" allow="bus" oneway="1"/>
    <type id="highway.cycleway" priority="1" numLanes="1" speed="5.56" allow="bicycle" oneway="0" width="1.00"/>
    <type id="highway.footway" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.ford" priority="1" numLanes="1" speed="2.78" allow="army" oneway="0"/>
    <type id="highway.living_street" priority="2" numLanes="1" speed="2.78" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.motorway" priority="14" numLanes="2" speed="39.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="9" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.path" priority="1" numLanes="1" speed="5.56" allow="pedestrian bicycle" oneway="0" width="2.00"/>
    <type id="highway.pedestrian" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.primary" priority="12" numLanes="2" speed="27.78" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.primary_link" priority="7" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.raceway" priority="15" numLanes="2" speed="83.33" allow="vip" oneway="0"/>
    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.secondary_link" priority="6" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.service" priority="1" numLanes="1" speed="5.56" allow="pedestrian delivery bicycle" oneway="0"/>
    <type id="highway.stairs" priority="1" numLanes="1" speed="1.39" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.step" priority="1" numLanes="1" speed="1.39" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.steps" priority="1" numLanes="1" speed="1.39" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.tertiary_link" priority="5" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.track" priority="1" numLanes="1" speed="5.56" allow="pedestrian motorcycle moped bicycle" oneway="0"/>
    <type id="highway.trunk" priority="13" numLanes="2" speed="27.78" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.trunk_link" priority="8" numLanes="1" speed="22.22" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.unclassified" priority="4" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.unsurfaced" priority="1" numLanes="1" speed="8.33" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="railway.highspeed" priority="21" numLanes="1" speed="69.44" allow="rail_fast" oneway="1"/>
    <type id="railway.light_rail" priority="19" numLanes="1" speed="27.78" allow="rail_urban" oneway="1"/>
    <type id="railway.preserved" priority="16" numLanes="1" speed="27.78" allow="rail" oneway="1"/>
    <type id="railway.rail" priority="20" numLanes="1" speed="44.44" allow="rail" oneway="1"/>
    <type id="railway.subway" priority="18" numLanes="1" speed="27.78" allow="rail_urban" oneway="1"/>
    <type id="railway.tram" priority="17" numLanes="1" speed="13.89" allow="tram" oneway="1"/>

    <edge id=":11_0" function="internal">
        <lane id=":11_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.53" length="8.20" shape="281.01,34.99 280.63,32.81 279.66,31.18 278.10,30.12 275.95,29.60"/>
    </edge>
    <edge id=":11_1" function="internal">
        <lane id=":11_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.16" length="12.82" shape="281.01,34.99 281.36,31.54 282.66,28.85 284.91,26.93 288.12,25.77"/>
    </edge>
    <edge id=":11_2" function="internal">
        <lane id=":11_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.68" length="8.29" shape="288.78,28.90 286.72,29.65 285.27,30.90 284.43,32.64 284.21,34.87"/>
    </edge>
    <edge id=":11_3" function="internal">
        <lane id=":11_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="12.91" shape="288.78,28.90 285.42,29.51 282.40,29.82 279.37,29.84 275.95,29.60"/>
    </edge>
    <edge id=":11_4" function="internal">
        <lane id=":11_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="11.94" shape="276.26,26.42 279.52,26.67 282.22,26.66 284.90,26.37 288.12,25.77"/>
    </edge>
    <edge id=":11_5" function="internal">
        <lane id=":11_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.03" length="12.89" shape="276.26,26.42 279.64,27.22 282.09,28.90 283.61,31.45 284.21,34.87"/>
    </edge>
    <edge id=":12_0" function="internal">
        <lane id=":12_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.17" length="9.05" shape="291.22,128.21 288.68,127.97 286.82,128.64 285.62,130.22 285.09,132.71"/>
    </edge>
    <edge id=":12_1" function="internal">
        <lane id=":12_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.87" shape="291.22,128.21 287.56,127.48 283.88,127.03 280.18,126.89 276.46,127.04"/>
    </edge>
    <edge id=":12_2" function="internal">
        <lane id=":12_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.79" length="14.67" shape="291.22,128.21 287.36,126.76 284.65,124.57 283.09,121.62 282.67,117.92"/>
    </edge>
    <edge id=":12_3" function="internal">
        <lane id=":12_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.43" length="10.23" shape="285.86,118.04 286.17,120.56 287.29,122.57 289.22,124.09 291.97,125.10"/>
    </edge>
    <edge id=":12_4" function="internal">
        <lane id=":12_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="14.69" shape="285.86,118.04 285.09,132.71"/>
    </edge>
    <edge id=":12_5" function="internal">
        <lane id=":12_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.44" length="14.48" shape="285.86,118.04 285.16,121.70 283.36,124.42 280.46,126.20 276.46,127.04"/>
    </edge>
    <edge id=":12_6" function="internal">
        <lane id=":12_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.03" length="9.75" shape="276.20,123.85 278.95,123.29 280.95,122.11 282.19,120.32 282.67,117.92"/>
    </edge>
    <edge id=":12_7" function="internal">
        <lane id=":12_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.88" shape="276.20,123.85 280.08,123.71 284.13,123.88 288.16,124.35 291.97,125.10"/>
    </edge>
    <edge id=":12_8" function="internal">
        <lane id=":12_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.78" length="2.65" shape="276.20,123.85 278.84,124.02"/>
    </edge>
    <edge id=":12_12" function="internal">
        <lane id=":12_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.78" length="12.21" shape="278.84,124.02 280.33,124.11 283.19,125.68 284.78,128.54 285.09,132.71"/>
    </edge>
    <edge id=":12_9" function="internal">
        <lane id=":12_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.23" length="9.12" shape="281.90,132.50 281.71,129.93 280.74,128.17 278.98,127.20 276.46,127.04"/>
    </edge>
    <edge id=":12_10" function="internal">
        <lane id=":12_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="14.60" shape="281.90,132.50 282.67,117.92"/>
    </edge>
    <edge id=":12_11" function="internal">
        <lane id=":12_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.73" length="14.89" shape="281.90,132.50 282.77,128.41 284.74,125.81 287.81,124.71 291.97,125.10"/>
    </edge>
    <edge id=":13_0" function="internal">
        <lane id=":13_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.20" length="9.05" shape="292.01,231.10 289.49,230.76 287.59,231.36 286.31,232.88 285.65,235.33"/>
    </edge>
    <edge id=":13_1" function="internal">
        <lane id=":13_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.76" shape="292.01,231.10 288.41,230.19 284.80,229.50 281.17,229.04 277.46,228.79"/>
    </edge>
    <edge id=":13_2" function="internal">
        <lane id=":13_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.00" length="4.09" shape="292.01,231.10 288.24,229.50"/>
    </edge>
    <edge id=":13_12" function="internal">
        <lane id=":13_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.00" length="10.85" shape="288.24,229.50 285.60,227.16 284.08,224.06 283.68,220.21"/>
    </edge>
    <edge id=":13_3" function="internal">
        <lane id=":13_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.67" length="10.62" shape="286.88,220.34 287.17,223.04 288.26,225.22 290.16,226.88 292.87,228.02"/>
    </edge>
    <edge id=":13_4" function="internal">
        <lane id=":13_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="15.04" shape="286.88,220.34 285.65,235.33"/>
    </edge>
    <edge id=":13_5" function="internal">
        <lane id=":13_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.07" length="4.36" shape="286.88,220.34 286.16,224.16 285.90,224.55"/>
    </edge>
    <edge id=":13_13" function="internal">
        <lane id=":13_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.07" length="10.06" shape="285.90,224.55 284.35,226.84 281.45,228.38 277.46,228.79"/>
    </edge>
    <edge id=":13_6" function="internal">
        <lane id=":13_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.59" length="9.27" shape="277.58,225.59 280.17,225.34 282.05,224.35 283.22,222.65 283.68,220.21"/>
    </edge>
    <edge id=":13_7" function="internal">
        <lane id=":13_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.52" shape="277.58,225.59 281.40,225.86 285.29,226.36 289.16,227.09 292.87,228.02"/>
    </edge>
    <edge id=":13_8" function="internal">
        <lane id=":13_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.90" length="4.37" shape="277.58,225.59 281.54,226.33 281.82,226.52"/>
    </edge>
    <edge id=":13_14" function="internal">
        <lane id=":13_14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.90" length="10.35" shape="281.82,226.52 284.21,228.19 285.58,231.19 285.65,235.33"/>
    </edge>
    <edge id=":13_9" function="internal">
        <lane id=":13_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.39" length="9.23" shape="282.47,234.94 282.43,232.33 281.58,230.43 279.93,229.25 277.46,228.79"/>
    </edge>
    <edge id=":13_10" function="internal">
        <lane id=":13_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.78" shape="282.47,234.94 283.68,220.21"/>
    </edge>
    <edge id=":13_11" function="internal">
        <lane id=":13_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.75" length="3.91" shape="282.47,234.94 283.50,231.17"/>
    </edge>
    <edge id=":13_15" function="internal">
        <lane id=":13_15_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.75" length="10.90" shape="283.50,231.17 283.56,230.94 285.66,228.45 288.76,227.47 292.87,228.02"/>
    </edge>
    <edge id=":14_0" function="internal">
        <lane id=":14_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.06" length="11.03" shape="248.47,397.13 247.06,394.49 245.24,392.49 243.02,391.12 240.40,390.40"/>
    </edge>
    <edge id=":14_1" function="internal">
        <lane id=":14_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="18.35" shape="248.47,397.13 247.56,393.02 247.53,388.13 248.15,383.23 249.22,379.06"/>
    </edge>
    <edge id=":14_2" function="internal">
        <lane id=":14_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.64" length="17.18" shape="248.47,397.13 247.72,393.23 248.84,389.83 251.85,386.93 256.74,384.54"/>
    </edge>
    <edge id=":14_3" function="internal">
        <lane id=":14_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.29" length="11.92" shape="257.85,387.55 254.24,389.25 251.97,391.21 251.03,393.43 251.43,395.92"/>
    </edge>
    <edge id=":14_4" function="internal">
        <lane id=":14_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="17.81" shape="257.85,387.55 253.84,388.82 249.22,389.88 244.55,390.50 240.40,390.40"/>
    </edge>
    <edge id=":14_5" function="internal">
        <lane id=":14_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.38" length="3.17" shape="257.85,387.55 254.76,388.27"/>
    </edge>
    <edge id=":14_12" function="internal">
        <lane id=":14_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.38" length="14.97" shape="254.76,388.27 252.35,388.83 249.08,387.85 248.04,384.59 249.22,379.06"/>
    </edge>
    <edge id=":14_6" function="internal">
        <lane id=":14_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="5.53" length="9.46" shape="252.25,380.11 251.63,383.00 252.17,384.70 253.88,385.22 256.74,384.54"/>
    </edge>
    <edge id=":14_7" function="internal">
        <lane id=":14_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="16.11" shape="252.25,380.11 251.17,383.93 250.52,388.05 250.53,392.16 251.43,395.92"/>
    </edge>
    <edge id=":14_8" function="internal">
        <lane id=":14_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="17.10" shape="252.25,380.11 250.03,385.04 247.32,388.39 244.11,390.18 240.40,390.40"/>
    </edge>
    <edge id=":14_9" function="internal">
        <lane id=":14_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.17" length="12.68" shape="240.85,387.24 243.36,387.01 245.59,385.57 247.55,382.92 249.22,379.06"/>
    </edge>
    <edge id=":14_10" function="internal">
        <lane id=":14_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="16.26" shape="240.85,387.24 244.76,387.35 248.89,386.80 252.98,385.79 256.74,384.54"/>
    </edge>
    <edge id=":14_11" function="internal">
        <lane id=":14_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="10.28" length="14.37" shape="240.85,387.24 244.31,388.18 247.23,389.94 249.61,392.52 251.43,395.92"/>
    </edge>
    <edge id=":15_0" function="internal">
        <lane id=":15_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="11.03" shape="268.86,481.19 266.12,479.75 263.84,479.24 261.43,479.41 258.31,480.00"/>
    </edge>
    <edge id=":15_1" function="internal">
        <lane id=":15_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="13.33" shape="268.86,481.19 266.16,479.04 264.25,476.54 262.90,473.63 261.88,470.26"/>
    </edge>
    <edge id=":15_2" function="internal">
        <lane id=":15_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="11.02" shape="264.99,469.47 265.78,472.55 266.65,474.79 268.09,476.63 270.57,478.49"/>
    </edge>
    <edge id=":15_3" function="internal">
        <lane id=":15_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.90" length="14.41" shape="264.99,469.47 265.41,473.43 264.43,476.50 262.07,478.69 258.31,480.00"/>
    </edge>
    <edge id=":15_4" function="internal">
        <lane id=":15_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.39" length="9.04" shape="257.70,476.86 260.05,476.04 261.54,474.67 262.15,472.74 261.88,470.26"/>
    </edge>
    <edge id=":15_5" function="internal">
        <lane id=":15_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="13.33" shape="257.70,476.86 261.18,476.34 264.39,476.31 267.46,476.97 270.57,478.49"/>
    </edge>
    <edge id=":16_0" function="internal">
        <lane id=":16_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.02" length="10.86" shape="387.81,12.67 386.63,9.44 385.01,7.34 382.95,6.39 380.45,6.57"/>
    </edge>
    <edge id=":16_1" function="internal">
        <lane id=":16_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.41" length="16.73" shape="387.81,12.67 387.24,7.69 388.51,4.59 391.63,3.37 396.60,4.03"/>
    </edge>
    <edge id=":16_2" function="internal">
        <lane id=":16_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="5.68" length="9.23" shape="395.76,7.11 393.02,6.75 391.30,7.43 390.60,9.14 390.91,11.88"/>
    </edge>
    <edge id=":16_3" function="internal">
        <lane id=":16_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.48" shape="395.76,7.11 392.01,6.29 388.11,5.85 384.20,5.91 380.45,6.57"/>
    </edge>
    <edge id=":16_4" function="internal">
        <lane id=":16_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="17.16" shape="379.60,3.49 383.61,2.83 388.10,2.77 392.58,3.20 396.60,4.03"/>
    </edge>
    <edge id=":16_5" function="internal">
        <lane id=":16_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.46" shape="379.60,3.49 383.53,3.12 384.01,3.31"/>
    </edge>
    <edge id=":16_6" function="internal">
        <lane id=":16_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.62" shape="384.01,3.31 386.72,4.40 389.18,7.32 390.91,11.88"/>
    </edge>
    <edge id=":17_0" function="internal">
        <lane id=":17_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.07" length="11.42" shape="401.93,150.01 398.62,151.26 396.26,152.91 394.84,154.97 394.36,157.43"/>
    </edge>
    <edge id=":17_1" function="internal">
        <lane id=":17_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="16.87" shape="401.93,150.01 397.97,150.85 393.58,151.31 389.19,151.29 385.21,150.73"/>
    </edge>
    <edge id=":17_2" function="internal">
        <lane id=":17_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.45" length="16.26" shape="401.93,150.01 397.17,150.65 394.05,149.48 392.58,146.49 392.74,141.70"/>
    </edge>
    <edge id=":17_3" function="internal">
        <lane id=":17_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="5.76" length="9.17" shape="395.89,142.24 395.80,144.94 396.63,146.63 398.39,147.29 401.07,146.93"/>
    </edge>
    <edge id=":17_4" function="internal">
        <lane id=":17_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.28" shape="395.89,142.24 395.30,145.99 394.81,149.81 394.49,153.64 394.36,157.43"/>
    </edge>
    <edge id=":17_5" function="internal">
        <lane id=":17_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.22" length="15.76" shape="395.89,142.24 394.54,146.74 392.31,149.66 389.20,150.99 385.21,150.73"/>
    </edge>
    <edge id=":17_6" function="internal">
        <lane id=":17_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.78" length="10.37" shape="385.94,147.62 388.45,147.74 390.42,146.80 391.85,144.78 392.74,141.70"/>
    </edge>
    <edge id=":17_7" function="internal">
        <lane id=":17_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.29" shape="385.94,147.62 389.68,148.19 393.53,148.21 397.36,147.76 401.07,146.93"/>
    </edge>
    <edge id=":17_8" function="internal">
        <lane id=":17_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.73" length="14.10" shape="385.94,147.62 389.64,148.98 392.27,151.07 393.84,153.89 394.36,157.43"/>
    </edge>
    <edge id=":17_9" function="internal">
        <lane id=":17_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.36" length="9.76" shape="391.16,157.42 390.80,155.02 389.68,153.11 387.82,151.68 385.21,150.73"/>
    </edge>
    <edge id=":17_10" function="internal">
        <lane id=":17_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.81" shape="391.16,157.42 391.30,153.55 391.64,149.53 392.14,145.53 392.74,141.70"/>
    </edge>
    <edge id=":17_11" function="internal">
        <lane id=":17_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.34" length="2.26" shape="391.16,157.42 391.55,155.19"/>
    </edge>
    <edge id=":17_12" function="internal">
        <lane id=":17_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.34" length="13.34" shape="391.55,155.19 391.79,153.86 393.65,150.92 396.75,148.61 401.07,146.93"/>
    </edge>
    <edge id=":18_0" function="internal">
        <lane id=":18_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="16.77" shape="406.10,259.54 406.85,263.51 407.27,267.86 407.27,272.21 406.76,276.19"/>
    </edge>
    <edge id=":18_1" function="internal">
        <lane id=":18_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.43" length="16.43" shape="406.10,259.54 406.60,264.39 405.31,267.48 402.24,268.79 397.39,268.33"/>
    </edge>
    <edge id=":18_2" function="internal">
        <lane id=":18_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="5.73" length="9.19" shape="398.12,265.21 400.83,265.47 402.55,264.73 403.27,263.01 402.99,260.30"/>
    </edge>
    <edge id=":18_3" function="internal">
        <lane id=":18_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.47" length="15.83" shape="398.12,265.21 402.59,266.82 405.53,269.18 406.91,272.31 406.76,276.19"/>
    </edge>
    <edge id=":18_4" function="internal">
        <lane id=":18_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.08" length="10.74" shape="403.63,275.51 403.69,273.02 402.66,270.99 400.56,269.43 397.39,268.33"/>
    </edge>
    <edge id=":18_5" function="internal">
        <lane id=":18_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.34" shape="403.63,275.51 404.15,271.76 404.15,267.90 403.74,264.04 402.99,260.30"/>
    </edge>
    <edge id=":19_0" function="internal">
        <lane id=":19_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.11" length="9.06" shape="390.29,361.76 389.76,359.25 388.56,357.69 386.69,357.07 384.15,357.39"/>
    </edge>
    <edge id=":19_1" function="internal">
        <lane id=":19_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="14.31" shape="390.29,361.76 390.11,358.12 390.09,354.61 390.26,351.10 390.66,347.48"/>
    </edge>
    <edge id=":19_2" function="internal">
        <lane id=":19_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="13.64" shape="393.83,347.94 393.43,351.45 393.27,354.73 393.30,358.02 393.49,361.55"/>
    </edge>
    <edge id=":19_3" function="internal">
        <lane id=":19_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.62" length="14.36" shape="393.83,347.94 392.84,351.18 390.90,353.84 388.00,355.91 384.15,357.39"/>
    </edge>
    <edge id=":19_4" function="internal">
        <lane id=":19_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.35" length="10.64" shape="383.30,354.30 386.25,353.19 388.46,351.69 389.93,349.78 390.66,347.48"/>
    </edge>
    <edge id=":19_5" function="internal">
        <lane id=":19_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.68" length="15.03" shape="383.30,354.30 387.52,353.77 390.62,354.80 392.61,357.40 393.49,361.55"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.59" length="7.26" shape="38.61,128.62 36.69,128.78 35.13,129.45 33.91,130.65 33.04,132.36"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.37" length="11.28" shape="38.61,128.62 35.65,128.10 33.27,126.87 31.45,124.93 30.20,122.29"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.88" length="7.39" shape="33.24,121.30 34.06,123.03 35.25,124.29 36.83,125.09 38.78,125.43"/>
    </edge>
    <edge id=":2_3" function="internal">
        <lane id=":2_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="11.35" shape="33.24,121.30 34.09,124.38 34.33,126.85 33.98,129.31 33.04,132.36"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="9.30" shape="30.02,131.30 30.87,128.70 31.18,126.81 30.96,124.91 30.20,122.29"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.11" length="3.32" shape="30.02,131.30 31.38,128.61 31.59,128.40"/>
    </edge>
    <edge id=":2_6" function="internal">
        <lane id=":2_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.11" length="8.10" shape="31.59,128.40 33.30,126.73 35.76,125.67 38.78,125.43"/>
    </edge>
    <edge id=":22_0" function="internal">
        <lane id=":22_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.10" length="9.54" shape="508.86,122.66 511.60,122.50 513.47,123.30 514.47,125.07 514.61,127.80"/>
    </edge>
    <edge id=":22_1" function="internal">
        <lane id=":22_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="3.91" length="3.18" shape="511.42,127.51 511.38,126.60 511.04,126.01 510.42,125.74 509.51,125.80"/>
    </edge>
    <edge id=":23_0" function="internal">
        <lane id=":23_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.10" shape="521.47,279.11 521.48,279.19"/>
    </edge>
    <edge id=":23_1" function="internal">
        <lane id=":23_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.10" shape="524.61,278.50 524.62,278.58"/>
    </edge>
    <edge id=":24_0" function="internal">
        <lane id=":24_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.17" shape="519.37,369.99 519.35,370.04 519.34,370.07 519.34,370.10 519.33,370.15"/>
    </edge>
    <edge id=":24_1" function="internal">
        <lane id=":24_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.50" shape="516.18,369.59 516.20,369.44 516.23,369.34 516.25,369.25 516.29,369.10"/>
    </edge>
    <edge id=":3_0" function="internal">
        <lane id=":3_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.99" shape="-1.13,263.93 -1.17,260.03 -0.86,255.95 -0.23,251.91 0.66,248.11"/>
    </edge>
    <edge id=":3_1" function="internal">
        <lane id=":3_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.98" length="15.03" shape="-1.13,263.93 -0.76,259.92 0.90,257.08 3.88,255.43 8.16,254.95"/>
    </edge>
    <edge id=":3_2" function="internal">
        <lane id=":3_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.48" length="9.54" shape="8.08,258.15 5.31,258.44 3.39,259.47 2.31,261.23 2.07,263.73"/>
    </edge>
    <edge id=":3_3" function="internal">
        <lane id=":3_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.63" length="15.24" shape="8.08,258.15 3.80,257.43 1.14,255.52 0.09,252.41 0.66,248.11"/>
    </edge>
    <edge id=":3_4" function="internal">
        <lane id=":3_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.03" length="9.07" shape="3.74,248.97 3.40,251.54 4.02,253.39 5.61,254.53 8.16,254.95"/>
    </edge>
    <edge id=":3_5" function="internal">
        <lane id=":3_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="14.92" shape="3.74,248.97 2.86,252.61 2.28,256.29 2.01,260.00 2.07,263.73"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="16.22" shape="9.04,391.91 7.66,388.22 6.60,384.19 5.88,380.08 5.54,376.15"/>
    </edge>
    <edge id=":4_1" function="internal">
        <lane id=":4_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.05" length="4.46" shape="9.04,391.91 7.99,388.03 8.07,387.59"/>
    </edge>
    <edge id=":4_6" function="internal">
        <lane id=":4_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.05" length="10.76" shape="8.07,387.59 8.60,384.77 10.87,382.14 14.79,380.13"/>
    </edge>
    <edge id=":4_2" function="internal">
        <lane id=":4_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.57" length="9.77" shape="15.87,383.14 13.28,384.44 11.77,386.12 11.33,388.17 11.96,390.60"/>
    </edge>
    <edge id=":4_3" function="internal">
        <lane id=":4_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.57" length="15.51" shape="15.87,383.14 11.50,384.03 8.32,383.17 6.33,380.54 5.54,376.15"/>
    </edge>
    <edge id=":4_4" function="internal">
        <lane id=":4_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="5.95" length="9.09" shape="8.74,376.03 9.20,378.60 10.37,380.14 12.23,380.65 14.79,380.13"/>
    </edge>
    <edge id=":4_5" function="internal">
        <lane id=":4_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.01" shape="8.74,376.03 9.03,379.77 9.65,383.48 10.62,387.10 11.96,390.60"/>
    </edge>
    <edge id=":5_0" function="internal">
        <lane id=":5_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.23" length="5.51" shape="36.49,481.35 35.17,480.78 34.16,479.94 33.46,478.82 33.09,477.43"/>
    </edge>
    <edge id=":5_1" function="internal">
        <lane id=":5_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="3.98" length="1.84" shape="36.25,476.97 36.38,477.44 36.61,477.81 36.95,478.09 37.39,478.28"/>
    </edge>
    <edge id=":7_0" function="internal">
        <lane id=":7_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.72" length="10.13" shape="156.48,136.84 153.87,137.41 151.83,138.63 150.35,140.51 149.43,143.04"/>
    </edge>
    <edge id=":7_1" function="internal">
        <lane id=":7_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="16.30" shape="156.48,136.84 152.54,136.91 148.36,136.57 144.21,135.90 140.36,135.00"/>
    </edge>
    <edge id=":7_2" function="internal">
        <lane id=":7_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.56" length="4.17" shape="156.48,136.84 152.68,136.50 152.37,136.32"/>
    </edge>
    <edge id=":7_12" function="internal">
        <lane id=":7_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.56" length="11.38" shape="152.37,136.32 149.75,134.79 147.68,131.70 146.47,127.24"/>
    </edge>
    <edge id=":7_3" function="internal">
        <lane id=":7_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.19" length="10.66" shape="149.63,126.76 150.46,129.94 151.84,132.15 153.76,133.39 156.22,133.65"/>
    </edge>
    <edge id=":7_4" function="internal">
        <lane id=":7_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="16.36" shape="149.63,126.76 150.07,130.70 150.22,134.92 150.02,139.13 149.43,143.04"/>
    </edge>
    <edge id=":7_5" function="internal">
        <lane id=":7_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.47" length="16.12" shape="149.63,126.76 149.69,131.49 148.17,134.45 145.05,135.61 140.36,135.00"/>
    </edge>
    <edge id=":7_6" function="internal">
        <lane id=":7_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="5.79" length="9.15" shape="141.21,131.91 143.87,132.26 145.64,131.60 146.50,129.92 146.47,127.24"/>
    </edge>
    <edge id=":7_7" function="internal">
        <lane id=":7_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.19" shape="141.21,131.91 144.88,132.80 148.65,133.43 152.45,133.74 156.22,133.65"/>
    </edge>
    <edge id=":7_8" function="internal">
        <lane id=":7_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.51" length="4.43" shape="141.21,131.91 145.31,133.57"/>
    </edge>
    <edge id=":7_13" function="internal">
        <lane id=":7_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.51" length="11.14" shape="145.31,133.57 145.50,133.65 148.30,136.08 149.61,139.21 149.43,143.04"/>
    </edge>
    <edge id=":7_9" function="internal">
        <lane id=":7_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.13" length="10.61" shape="146.31,142.35 146.38,139.87 145.41,137.82 143.41,136.19 140.36,135.00"/>
    </edge>
    <edge id=":7_10" function="internal">
        <lane id=":7_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.19" shape="146.31,142.35 146.89,138.62 147.07,134.82 146.91,131.00 146.47,127.24"/>
    </edge>
    <edge id=":7_11" function="internal">
        <lane id=":7_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.05" length="14.24" shape="146.31,142.35 147.59,138.80 149.67,136.16 152.55,134.45 156.22,133.65"/>
    </edge>
    <edge id=":8_0" function="internal">
        <lane id=":8_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.43" length="13.95" shape="132.88,253.60 129.22,255.49 126.58,257.79 124.98,260.51 124.40,263.63"/>
    </edge>
    <edge id=":8_1" function="internal">
        <lane id=":8_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="18.08" shape="132.88,253.60 128.91,255.06 124.31,256.50 119.66,257.70 115.50,258.48"/>
    </edge>
    <edge id=":8_2" function="internal">
        <lane id=":8_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.38" length="17.39" shape="132.88,253.60 127.74,254.95 124.47,254.08 123.07,251.00 123.55,245.71"/>
    </edge>
    <edge id=":8_3" function="internal">
        <lane id=":8_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="5.59" length="9.34" shape="126.67,246.40 126.42,249.24 127.17,250.89 128.92,251.35 131.68,250.63"/>
    </edge>
    <edge id=":8_4" function="internal">
        <lane id=":8_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="17.40" shape="126.67,246.40 125.88,250.45 125.17,254.97 124.64,259.52 124.40,263.63"/>
    </edge>
    <edge id=":8_5" function="internal">
        <lane id=":8_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="10.26" length="17.62" shape="126.67,246.40 125.07,251.25 122.68,254.88 119.49,257.29 115.50,258.48"/>
    </edge>
    <edge id=":8_6" function="internal">
        <lane id=":8_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.09" length="13.68" shape="115.08,255.31 118.06,254.38 120.47,252.48 122.30,249.58 123.55,245.71"/>
    </edge>
    <edge id=":8_7" function="internal">
        <lane id=":8_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="17.28" shape="115.08,255.31 119.12,254.56 123.50,253.43 127.83,252.06 131.68,250.63"/>
    </edge>
    <edge id=":8_8" function="internal">
        <lane id=":8_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.76" length="2.35" shape="115.08,255.31 117.44,255.34"/>
    </edge>
    <edge id=":8_12" function="internal">
        <lane id=":8_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.76" length="12.44" shape="117.44,255.34 119.23,255.36 122.16,256.76 123.89,259.52 124.40,263.63"/>
    </edge>
    <edge id=":8_9" function="internal">
        <lane id=":8_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.21" length="9.05" shape="121.20,263.57 120.89,261.06 119.83,259.37 118.04,258.51 115.50,258.48"/>
    </edge>
    <edge id=":8_10" function="internal">
        <lane id=":8_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="18.04" shape="121.20,263.57 121.46,259.36 122.01,254.60 122.74,249.86 123.55,245.71"/>
    </edge>
    <edge id=":8_11" function="internal">
        <lane id=":8_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="10.57" length="17.70" shape="121.20,263.57 121.92,259.47 123.90,255.95 127.16,253.00 131.68,250.63"/>
    </edge>
    <edge id=":9_0" function="internal">
        <lane id=":9_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.44" length="9.27" shape="135.66,344.43 133.80,343.31 131.71,342.77 129.39,342.83 126.86,343.48"/>
    </edge>
    <edge id=":9_1" function="internal">
        <lane id=":9_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="12.61" shape="135.66,344.43 133.20,342.13 131.49,339.77 130.28,337.10 129.33,333.84"/>
    </edge>
    <edge id=":9_2" function="internal">
        <lane id=":9_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="10.62" shape="132.44,333.07 133.22,336.06 134.05,338.14 135.39,339.91 137.68,341.95"/>
    </edge>
    <edge id=":9_3" function="internal">
        <lane id=":9_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.02" length="13.20" shape="132.44,333.07 132.81,336.62 132.00,339.53 130.02,341.82 126.86,343.48"/>
    </edge>
    <edge id=":9_4" function="internal">
        <lane id=":9_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.52" length="8.40" shape="125.78,340.46 127.79,339.41 129.06,337.95 129.57,336.10 129.33,333.84"/>
    </edge>
    <edge id=":9_5" function="internal">
        <lane id=":9_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.74" length="2.96" shape="125.78,340.46 128.65,339.74"/>
    </edge>
    <edge id=":9_6" function="internal">
        <lane id=":9_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.74" length="9.59" shape="128.65,339.74 129.14,339.62 132.25,339.59 135.09,340.36 137.68,341.95"/>
    </edge>

    <edge id="-1000" from="2" to="1" priority="10" type="highway.tertiary" shape="33.31,126.75 30.05,116.61 26.93,106.46 24.07,96.28 21.59,86.06 19.57,75.78 18.07,65.44 17.10,55.03 16.65,44.57 16.66,34.05 17.05,23.49 17.70,12.89 18.49,2.28">
        <lane id="-1000_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="121.97" shape="30.20,122.29 28.52,117.09 25.39,106.91 22.52,96.69 20.03,86.40 17.99,76.05 16.48,65.63 15.50,55.14 15.05,44.60 15.06,34.02 15.45,23.41 16.10,12.78 16.89,2.16"/>
    </edge>
    <edge id="-1001" from="7" to="2" priority="11" type="highway.secondary" shape="149.39,135.82 132.12,131.08 91.91,129.80 33.31,126.75">
        <lane id="-1001_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="102.15" shape="140.36,135.00 131.88,132.67 91.84,131.40 38.61,128.62"/>
    </edge>
    <edge id="-1002" from="3" to="2" priority="3" type="highway.residential" shape="0.00,256.36 13.32,209.04 22.76,172.96 18.44,169.13 33.31,126.75">
        <lane id="-1002_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="123.78" shape="0.66,248.11 11.77,208.62 20.96,173.51 16.58,169.61 30.02,131.30"/>
    </edge>
    <edge id="-1003" from="8" to="3" priority="11" type="highway.secondary" shape="122.94,255.89 93.32,259.78 93.03,252.82 51.68,257.61 0.00,256.36">
        <lane id="-1003_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="114.60" shape="115.50,258.48 91.79,261.60 91.50,254.61 51.76,259.21 8.08,258.15"/>
    </edge>
    <edge id="-1004" from="4" to="3" priority="10" type="highway.tertiary" shape="7.46,384.45 6.51,359.51 0.00,256.36">
        <lane id="-1004_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="112.42" shape="5.54,376.15 4.91,359.59 -1.13,263.93"/>
    </edge>
    <edge id="-1005" from="9" to="4" priority="10" type="highway.tertiary">
        <lane id="-1005_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="117.86" shape="126.86,343.48 15.87,383.14"/>
    </edge>
    <edge id="-1006" from="5" to="4" priority="11" type="highway.secondary" shape="34.96,479.24 33.37,468.29 31.60,457.38 29.50,446.57 26.96,435.90 23.90,425.36 20.33,414.98 16.32,404.72 11.98,394.56 7.46,384.45">
        <lane id="-1006_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="89.24" shape="33.09,477.43 31.79,468.53 30.03,457.66 27.94,446.91 25.41,436.30 22.37,425.85 18.83,415.53 14.84,405.33 10.51,395.20 9.04,391.91"/>
    </edge>
    <edge id="-1008" from="11" to="7" priority="10" type="highway.tertiary" shape="282.39,28.62 232.84,23.84 159.23,9.68 134.27,10.10 136.36,44.82 135.76,45.59 149.39,135.82">
        <lane id="-1008_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="257.79" shape="275.95,29.60 232.61,25.43 159.09,11.28 135.97,11.67 137.99,45.32 137.44,46.03 149.63,126.76"/>
    </edge>
    <edge id="-1009" from="7" to="11" priority="10" type="highway.tertiary" shape="149.39,135.82 135.76,45.59 136.36,44.82 134.27,10.10 159.23,9.68 232.84,23.84 282.39,28.62">
        <lane id="-1009_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="265.17" shape="146.47,127.24 134.07,45.14 134.73,44.31 132.57,8.53 159.37,8.08 233.06,22.25 276.26,26.42"/>
    </edge>
    <edge id="-1010" from="12" to="7" priority="11" type="highway.secondary">
        <lane id="-1010_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="120.38" shape="276.46,127.04 156.48,136.84"/>
    </edge>
    <edge id="-1011" from="8" to="7" priority="11" type="highway.secondary" shape="122.94,255.89 125.15,245.88 127.35,235.88 129.55,225.87 131.76,215.86 133.96,205.86 136.16,195.85 138.37,185.85 140.57,175.84 142.77,165.84 144.98,155.83 147.18,145.82 149.39,135.82">
        <lane id="-1011_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="105.83" shape="123.55,245.71 123.58,245.54 125.79,235.53 127.99,225.53 130.19,215.52 132.40,205.51 134.60,195.51 136.80,185.50 139.01,175.50 141.21,165.49 143.42,155.49 145.62,145.48 146.31,142.35"/>
    </edge>
    <edge id="-1012" from="13" to="8" priority="10" type="highway.tertiary" shape="285.00,227.46 274.49,227.08 263.99,226.78 253.53,226.64 243.10,226.74 232.73,227.14 222.42,227.89 212.18,229.03 202.01,230.60 191.92,232.59 181.91,234.99 171.96,237.80 162.07,240.95 152.24,244.40 142.45,248.10 132.69,251.95 122.94,255.89">
        <lane id="-1012_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="148.18" shape="277.46,228.79 274.44,228.68 263.96,228.38 253.52,228.24 243.14,228.34 232.82,228.73 222.57,229.48 212.39,230.62 202.29,232.17 192.26,234.15 182.31,236.54 172.42,239.33 162.58,242.47 152.79,245.91 143.03,249.59 133.28,253.44 132.88,253.60"/>
    </edge>
    <edge id="-1013" from="9" to="8" priority="10" type="highway.tertiary" shape="132.46,339.78 129.89,329.45 127.52,319.09 125.55,308.69 124.09,298.24 123.17,287.72 122.77,277.15 122.75,266.53 122.94,255.89">
        <lane id="-1013_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="70.99" shape="129.33,333.84 128.33,329.82 125.96,319.42 123.97,308.95 122.50,298.42 121.58,287.82 121.17,277.18 121.15,266.52 121.20,263.57"/>
    </edge>
    <edge id="-1014" from="14" to="9" priority="3" type="highway.residential" shape="247.19,389.75 236.47,388.23 225.83,386.53 215.34,384.48 205.07,381.94 195.06,378.79 185.35,374.98 175.94,370.46 166.82,365.28 157.98,359.49 149.34,353.21 140.86,346.58 132.46,339.78">
        <lane id="-1014_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="116.36" shape="240.40,390.40 236.23,389.81 225.55,388.10 214.99,386.04 204.64,383.48 194.53,380.30 184.71,376.44 175.20,371.88 165.99,366.64 157.07,360.81 148.38,354.49 139.86,347.84 135.66,344.43"/>
    </edge>
    <edge id="-1015" from="15" to="5" priority="10" type="highway.tertiary" shape="265.25,477.02 254.62,479.09 243.99,481.11 233.34,483.05 222.68,484.88 211.99,486.56 201.29,488.08 190.56,489.43 179.82,490.62 169.05,491.67 158.26,492.60 147.47,493.45 136.67,494.25 126.29,494.15 115.93,493.91 105.61,493.41 95.35,492.56 85.14,491.28 75.01,489.56 64.93,487.41 54.91,484.91 44.93,482.14 34.96,479.24">
        <lane id="-1015_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="224.47" shape="258.31,480.00 254.93,480.66 244.28,482.69 233.62,484.63 222.94,486.46 212.23,488.14 201.50,489.66 190.75,491.02 179.98,492.21 169.19,493.26 158.40,494.19 147.59,495.04 136.72,495.85 126.27,495.75 115.88,495.51 105.51,495.01 95.18,494.15 84.91,492.86 74.71,491.13 64.57,488.97 54.50,486.45 44.49,483.68 36.49,481.35"/>
    </edge>
    <edge id="-1016" from="16" to="11" priority="3" type="highway.residential" shape="387.04,3.09 376.65,5.96 366.26,8.80 355.85,11.59 345.42,14.29 334.97,16.89 324.49,19.39 313.99,21.80 303.47,24.12 292.93,26.38 282.39,28.62">
        <lane id="-1016_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="94.37" shape="380.45,6.57 377.07,7.51 366.67,10.35 356.26,13.13 345.81,15.84 335.35,18.44 324.86,20.95 314.34,23.36 303.81,25.68 293.27,27.95 288.78,28.90"/>
    </edge>
    <edge id="-1017" from="12" to="11" priority="11" type="highway.secondary" shape="284.01,124.82 284.89,101.19 282.39,28.62">
        <lane id="-1017_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="82.99" shape="282.67,117.92 283.29,101.19 281.01,34.99"/>
    </edge>
    <edge id="-1018" from="17" to="12" priority="10" type="highway.tertiary" shape="392.78,150.89 332.37,136.56 284.01,124.82">
        <lane id="-1018_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="96.65" shape="385.21,150.73 331.99,138.11 291.22,128.21"/>
    </edge>
    <edge id="-1019" from="13" to="12" priority="3" type="highway.residential" shape="285.00,227.46 287.21,170.35 281.07,169.67 284.01,124.82">
        <lane id="-1019_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="93.37" shape="283.68,220.21 285.55,171.78 279.37,171.09 281.90,132.50"/>
    </edge>
    <edge id="-1020" from="18" to="13" priority="11" type="highway.secondary" shape="406.71,268.86 386.59,264.16 364.48,254.13 352.08,246.33 285.00,227.46">
        <lane id="-1020_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="112.42" shape="397.39,268.33 386.07,265.68 363.72,255.54 351.43,247.81 292.01,231.10"/>
    </edge>
    <edge id="-1021" from="14" to="13" priority="3" type="highway.residential" shape="247.19,389.75 250.64,379.86 254.05,369.96 257.38,360.04 260.59,350.09 263.65,340.11 266.53,330.09 269.21,320.02 271.68,309.90 273.94,299.73 275.98,289.52 277.83,279.25 279.50,268.95 281.02,258.61 282.41,248.24 283.73,237.86 285.00,227.46">
        <lane id="-1021_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="148.28" shape="249.22,379.06 252.54,369.44 255.86,359.54 259.07,349.61 262.12,339.66 264.99,329.66 267.66,319.62 270.12,309.54 272.37,299.40 274.41,289.22 276.25,278.98 277.92,268.71 279.43,258.39 280.83,248.04 282.14,237.66 282.47,234.94"/>
    </edge>
    <edge id="-1022" from="19" to="14" priority="11" type="highway.secondary" shape="391.37,353.74 294.09,380.54 280.02,377.72 247.19,389.75">
        <lane id="-1022_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="131.39" shape="384.15,357.39 294.15,382.18 280.15,379.38 257.85,387.55"/>
    </edge>
    <edge id="-1023" from="15" to="14" priority="11" type="highway.secondary" shape="265.25,477.02 258.04,448.63 258.77,437.76 252.64,403.11 247.19,389.75">
        <lane id="-1023_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="74.88" shape="261.88,470.26 256.43,448.78 257.16,437.85 251.10,403.56 248.47,397.13"/>
    </edge>
    <edge id="-1025" from="21" to="16" priority="10" type="highway.tertiary" shape="523.96,0.00 513.50,3.35 503.03,6.52 492.56,9.34 482.07,11.66 471.57,13.35 461.06,14.34 450.53,14.58 439.98,14.06 429.41,12.85 418.83,11.00 408.24,8.66 397.64,5.97 387.04,3.09">
        <lane id="-1025_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="131.39" shape="524.44,1.52 513.97,4.88 503.47,8.06 492.94,10.89 482.37,13.23 471.78,14.94 461.15,15.94 450.50,16.18 439.85,15.66 429.18,14.43 418.52,12.57 407.87,10.22 397.23,7.51 395.76,7.11"/>
    </edge>
    <edge id="-1026" from="17" to="16" priority="3" type="highway.residential" shape="392.78,150.89 394.61,140.24 396.33,129.60 397.83,118.97 399.01,108.36 399.80,97.75 400.14,87.17 399.98,76.60 399.32,66.05 398.16,55.53 396.55,45.02 394.55,34.52 392.23,24.04 389.69,13.56 387.04,3.09">
        <lane id="-1026_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="130.39" shape="392.74,141.70 393.03,139.98 394.75,129.36 396.24,118.77 397.42,108.21 398.21,97.67 398.54,87.15 398.38,76.66 397.72,66.19 396.57,55.73 394.97,45.29 392.98,34.84 390.67,24.40 388.13,13.95 387.81,12.67"/>
    </edge>
    <edge id="-1027" from="22" to="17" priority="3" type="highway.residential" shape="513.41,123.36 430.69,140.38 392.78,150.89">
        <lane id="-1027_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="110.32" shape="509.51,125.80 431.06,141.94 401.93,150.01"/>
    </edge>
    <edge id="-1028" from="18" to="17" priority="10" type="highway.tertiary" shape="406.71,268.86 404.15,258.29 401.69,247.70 399.43,237.10 397.45,226.45 395.82,215.77 394.55,205.05 393.65,194.28 393.10,183.47 392.82,172.63 392.75,161.76 392.78,150.89">
        <lane id="-1028_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="103.89" shape="402.99,260.30 402.59,258.66 400.13,248.05 397.86,237.41 395.88,226.72 394.23,215.99 392.96,205.21 392.06,194.38 391.50,183.53 391.22,172.65 391.15,161.76 391.16,157.42"/>
    </edge>
    <edge id="-1029" from="19" to="18" priority="10" type="highway.tertiary" shape="391.37,353.74 392.92,343.07 394.52,332.40 396.23,321.75 398.08,311.13 400.07,300.53 402.19,289.96 404.43,279.41 406.71,268.86">
        <lane id="-1029_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="73.15" shape="390.66,347.48 391.34,342.83 392.94,332.15 394.65,321.49 396.50,310.84 398.50,300.23 400.63,289.64 402.86,279.07 403.63,275.51"/>
    </edge>
    <edge id="-1031" from="23" to="22" priority="11" type="highway.secondary" shape="523.05,278.84 520.81,268.58 518.64,258.30 516.61,248.02 514.78,237.73 513.20,227.42 511.90,217.10 510.93,206.75 510.28,196.39 509.97,186.00 509.98,175.60 510.28,165.17 510.83,154.74 511.58,144.29 512.46,133.83 513.41,123.36">
        <lane id="-1031_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="152.88" shape="521.48,279.19 519.25,268.91 517.08,258.62 515.04,248.32 513.20,237.99 511.61,227.65 510.31,217.27 509.33,206.88 508.68,196.46 508.37,186.03 508.38,175.57 508.68,165.11 509.23,154.64 509.98,144.16 510.86,133.69 511.42,127.51"/>
    </edge>
    <edge id="-1032" from="24" to="23" priority="10" type="highway.tertiary" shape="517.78,369.71 520.65,359.74 523.25,349.76 525.32,339.75 526.70,329.70 527.29,319.61 527.08,309.47 526.17,299.28 524.75,289.07 523.05,278.84">
        <lane id="-1032_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="91.32" shape="516.29,369.10 519.11,359.32 521.69,349.40 523.75,339.48 525.11,329.55 525.69,319.58 525.48,309.55 524.58,299.46 523.16,289.31 521.47,279.11"/>
    </edge>
    <edge id="-1033" from="25" to="24" priority="11" type="highway.secondary" shape="488.47,506.76 508.93,425.51 510.81,408.88 517.78,369.71">
        <lane id="-1033_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="140.03" shape="486.91,506.36 507.35,425.22 509.22,408.65 516.18,369.59"/>
    </edge>
    <edge id="1000" from="1" to="2" priority="10" type="highway.tertiary" shape="18.49,2.28 17.70,12.89 17.05,23.49 16.66,34.05 16.65,44.57 17.10,55.03 18.07,65.44 19.57,75.78 21.59,86.06 24.07,96.28 26.93,106.46 30.05,116.61 33.31,126.75">
        <lane id="1000_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="120.73" shape="20.09,2.40 19.29,13.00 18.64,23.57 18.26,34.08 18.25,44.54 18.70,54.92 19.66,65.25 21.15,75.51 23.15,85.72 25.62,95.88 28.46,106.01 31.58,116.13 33.24,121.30"/>
    </edge>
    <edge id="1001" from="2" to="7" priority="11" type="highway.secondary" shape="33.31,126.75 91.91,129.80 132.12,131.08 149.39,135.82">
        <lane id="1001_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="102.85" shape="38.78,125.43 91.97,128.20 132.36,129.48 141.21,131.91"/>
    </edge>
    <edge id="1002" from="2" to="3" priority="3" type="highway.residential" shape="33.31,126.75 18.44,169.13 22.76,172.96 13.32,209.04 0.00,256.36">
        <lane id="1002_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="123.47" shape="33.04,132.36 20.31,168.65 24.56,172.42 14.86,209.46 3.74,248.97"/>
    </edge>
    <edge id="1003" from="3" to="8" priority="11" type="highway.secondary" shape="0.00,256.36 51.68,257.61 93.03,252.82 93.32,259.78 122.94,255.89">
        <lane id="1003_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="114.05" shape="8.16,254.95 51.61,256.00 94.56,251.04 94.85,257.97 115.08,255.31"/>
    </edge>
    <edge id="1004" from="3" to="4" priority="10" type="highway.tertiary" shape="0.00,256.36 6.51,359.51 7.46,384.45">
        <lane id="1004_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="112.50" shape="2.07,263.73 8.10,359.42 8.74,376.03"/>
    </edge>
    <edge id="1005" from="4" to="9" priority="10" type="highway.tertiary">
        <lane id="1005_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="117.86" shape="14.79,380.13 125.78,340.46"/>
    </edge>
    <edge id="1006" from="4" to="5" priority="11" type="highway.secondary" shape="7.46,384.45 11.98,394.56 16.32,404.72 20.33,414.98 23.90,425.36 26.96,435.90 29.50,446.57 31.60,457.38 33.37,468.29 34.96,479.24">
        <lane id="1006_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="90.12" shape="11.96,390.60 13.44,393.92 17.80,404.11 21.84,414.43 25.43,424.88 28.50,435.49 31.07,446.24 33.18,457.10 34.95,468.04 36.25,476.97"/>
    </edge>
    <edge id="1007" from="5" to="15" priority="10" type="highway.tertiary" shape="34.96,479.24 44.93,482.14 54.91,484.91 64.93,487.41 75.01,489.56 85.14,491.28 95.35,492.56 105.61,493.41 115.93,493.91 126.29,494.15 136.67,494.25 147.47,493.45 158.26,492.60 169.05,491.67 179.82,490.62 190.56,489.43 201.29,488.08 211.99,486.56 222.68,484.88 233.34,483.05 243.99,481.11 254.62,479.09 265.25,477.02">
        <lane id="1007_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="222.95" shape="37.39,478.28 45.36,480.60 55.32,483.36 65.29,485.85 75.31,487.98 85.38,489.70 95.51,490.97 105.72,491.82 115.99,492.31 126.32,492.55 136.62,492.65 147.35,491.85 158.13,491.00 168.90,490.07 179.65,489.03 190.38,487.84 201.08,486.49 211.76,484.97 222.42,483.30 233.06,481.48 243.69,479.54 254.32,477.52 257.70,476.86"/>
    </edge>
    <edge id="1010" from="7" to="12" priority="11" type="highway.secondary">
        <lane id="1010_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="120.38" shape="156.22,133.65 276.20,123.85"/>
    </edge>
    <edge id="1011" from="7" to="8" priority="11" type="highway.secondary" shape="149.39,135.82 147.18,145.82 144.98,155.83 142.77,165.84 140.57,175.84 138.37,185.85 136.16,195.85 133.96,205.86 131.76,215.86 129.55,225.87 127.35,235.88 125.15,245.88 122.94,255.89">
        <lane id="1011_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="105.83" shape="149.43,143.04 148.74,146.17 146.54,156.17 144.34,166.18 142.13,176.19 139.93,186.19 137.73,196.20 135.52,206.20 133.32,216.21 131.12,226.21 128.91,236.22 126.71,246.23 126.67,246.40"/>
    </edge>
    <edge id="1012" from="8" to="13" priority="10" type="highway.tertiary" shape="122.94,255.89 132.69,251.95 142.45,248.10 152.24,244.40 162.07,240.95 171.96,237.80 181.91,234.99 191.92,232.59 202.01,230.60 212.18,229.03 222.42,227.89 232.73,227.14 243.10,226.74 253.53,226.64 263.99,226.78 274.49,227.08 285.00,227.46">
        <lane id="1012_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="149.52" shape="131.68,250.63 132.10,250.46 141.87,246.60 151.69,242.90 161.56,239.43 171.50,236.26 181.50,233.45 191.58,231.02 201.74,229.02 211.97,227.45 222.27,226.29 232.64,225.54 243.06,225.14 253.53,225.04 264.03,225.18 274.54,225.48 277.58,225.59"/>
    </edge>
    <edge id="1013" from="8" to="9" priority="10" type="highway.tertiary" shape="122.94,255.89 122.75,266.53 122.77,277.15 123.17,287.72 124.09,298.24 125.55,308.69 127.52,319.09 129.89,329.45 132.46,339.78">
        <lane id="1013_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="70.15" shape="124.40,263.63 124.35,266.54 124.37,277.12 124.77,287.62 125.68,298.06 127.13,308.43 129.09,318.77 131.44,329.08 132.44,333.07"/>
    </edge>
    <edge id="1014" from="9" to="14" priority="3" type="highway.residential" shape="132.46,339.78 140.86,346.58 149.34,353.21 157.98,359.49 166.82,365.28 175.94,370.46 185.35,374.98 195.06,378.79 205.07,381.94 215.34,384.48 225.83,386.53 236.47,388.23 247.19,389.75">
        <lane id="1014_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="114.63" shape="137.68,341.95 141.86,345.33 150.31,351.93 158.88,358.17 167.66,363.91 176.68,369.04 185.99,373.51 195.59,377.28 205.50,380.40 215.69,382.91 226.11,384.95 236.71,386.65 240.85,387.24"/>
    </edge>
    <edge id="1016" from="11" to="16" priority="3" type="highway.residential" shape="282.39,28.62 292.93,26.38 303.47,24.12 313.99,21.80 324.49,19.39 334.97,16.89 345.42,14.29 355.85,11.59 366.26,8.80 376.65,5.96 387.04,3.09">
        <lane id="1016_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="94.17" shape="288.12,25.77 292.60,24.82 303.13,22.56 313.64,20.24 324.13,17.83 334.59,15.33 345.03,12.74 355.44,10.04 365.84,7.26 376.23,4.42 379.60,3.49"/>
    </edge>
    <edge id="1017" from="11" to="12" priority="11" type="highway.secondary" shape="282.39,28.62 284.89,101.19 284.01,124.82">
        <lane id="1017_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="83.22" shape="284.21,34.87 286.50,101.19 285.86,118.04"/>
    </edge>
    <edge id="1018" from="12" to="17" priority="10" type="highway.tertiary" shape="284.01,124.82 332.37,136.56 392.78,150.89">
        <lane id="1018_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="96.63" shape="291.97,125.10 332.74,135.00 385.94,147.62"/>
    </edge>
    <edge id="1019" from="12" to="13" priority="3" type="highway.residential" shape="284.01,124.82 281.07,169.67 287.21,170.35 285.00,227.46">
        <lane id="1019_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="93.20" shape="285.09,132.71 282.76,168.25 288.86,168.92 286.88,220.34"/>
    </edge>
    <edge id="1020" from="13" to="18" priority="11" type="highway.secondary" shape="285.00,227.46 352.08,246.33 364.48,254.13 386.59,264.16 406.71,268.86">
        <lane id="1020_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="112.28" shape="292.87,228.02 352.74,244.85 365.24,252.72 387.10,262.64 398.12,265.21"/>
    </edge>
    <edge id="1021" from="13" to="14" priority="3" type="highway.residential" shape="285.00,227.46 283.73,237.86 282.41,248.24 281.02,258.61 279.50,268.95 277.83,279.25 275.98,289.52 273.94,299.73 271.68,309.90 269.21,320.02 266.53,330.09 263.65,340.11 260.59,350.09 257.38,360.04 254.05,369.96 250.64,379.86 247.19,389.75">
        <lane id="1021_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="148.97" shape="285.65,235.33 285.32,238.06 284.00,248.45 282.60,258.83 281.08,269.19 279.41,279.52 277.56,289.82 275.50,300.06 273.24,310.26 270.76,320.41 268.07,330.52 265.18,340.57 262.12,350.57 258.90,360.54 255.57,370.48 252.25,380.11"/>
    </edge>
    <edge id="1022" from="14" to="19" priority="11" type="highway.secondary" shape="247.19,389.75 280.02,377.72 294.09,380.54 391.37,353.74">
        <lane id="1022_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="131.67" shape="256.74,384.54 279.89,376.06 294.03,378.89 383.30,354.30"/>
    </edge>
    <edge id="1023" from="14" to="15" priority="11" type="highway.secondary" shape="247.19,389.75 252.64,403.11 258.77,437.76 258.04,448.63 265.25,477.02">
        <lane id="1023_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="75.32" shape="251.43,395.92 254.19,402.67 260.37,437.68 259.66,448.49 264.99,469.47"/>
    </edge>
    <edge id="1024" from="15" to="19" priority="3" type="highway.residential" shape="265.25,477.02 274.19,482.66 283.16,488.14 292.21,493.31 301.38,498.02 310.69,502.17 320.16,505.67 329.81,508.46 339.64,510.54 349.65,511.90 359.82,512.62 370.13,512.77 380.56,512.47 391.06,511.85 401.61,511.08 391.37,353.74">
        <lane id="1024_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="284.60" shape="270.57,478.49 275.03,481.30 283.97,486.76 292.98,491.90 302.07,496.58 311.29,500.69 320.66,504.15 330.20,506.91 339.91,508.96 349.81,510.31 359.89,511.02 370.12,511.17 380.49,510.87 390.96,510.26 399.91,509.60 390.29,361.76"/>
    </edge>
    <edge id="1025" from="16" to="21" priority="10" type="highway.tertiary" shape="387.04,3.09 397.64,5.97 408.24,8.66 418.83,11.00 429.41,12.85 439.98,14.06 450.53,14.58 461.06,14.34 471.57,13.35 482.07,11.66 492.56,9.34 503.03,6.52 513.50,3.35 523.96,0.00">
        <lane id="1025_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="129.55" shape="396.60,4.03 398.05,4.42 408.61,7.10 419.14,9.43 429.64,11.26 440.11,12.47 450.55,12.98 460.97,12.74 471.37,11.76 481.77,10.08 492.18,7.78 502.59,4.98 513.02,1.82 523.47,-1.52"/>
    </edge>
    <edge id="1026" from="16" to="17" priority="3" type="highway.residential" shape="387.04,3.09 389.69,13.56 392.23,24.04 394.55,34.52 396.55,45.02 398.16,55.53 399.32,66.05 399.98,76.60 400.14,87.17 399.80,97.75 399.01,108.36 397.83,118.97 396.33,129.60 394.61,140.24 392.78,150.89">
        <lane id="1026_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="131.73" shape="390.91,11.88 391.24,13.18 393.78,23.67 396.11,34.20 398.13,44.74 399.75,55.32 400.91,65.92 401.58,76.54 401.74,87.18 401.40,97.84 400.61,108.50 399.42,119.17 397.91,129.84 396.19,140.50 395.89,142.24"/>
    </edge>
    <edge id="1027" from="17" to="22" priority="3" type="highway.residential" shape="392.78,150.89 430.69,140.38 513.41,123.36">
        <lane id="1027_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="110.54" shape="401.07,146.93 430.31,138.82 508.86,122.66"/>
    </edge>
    <edge id="1028" from="17" to="18" priority="10" type="highway.tertiary" shape="392.78,150.89 392.75,161.76 392.82,172.63 393.10,183.47 393.65,194.28 394.55,205.05 395.82,215.77 397.45,226.45 399.43,237.10 401.69,247.70 404.15,258.29 406.71,268.86">
        <lane id="1028_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="103.12" shape="394.36,157.43 394.35,161.76 394.42,172.60 394.70,183.41 395.25,194.17 396.14,204.89 397.40,215.56 399.03,226.19 401.00,236.78 403.25,247.36 405.70,257.92 406.10,259.54"/>
    </edge>
    <edge id="1029" from="18" to="19" priority="10" type="highway.tertiary" shape="406.71,268.86 404.43,279.41 402.19,289.96 400.07,300.53 398.08,311.13 396.23,321.75 394.52,332.40 392.92,343.07 391.37,353.74">
        <lane id="1029_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="72.93" shape="406.76,276.19 405.99,279.74 403.76,290.28 401.64,300.84 399.65,311.41 397.81,322.02 396.10,332.65 394.50,343.30 393.83,347.94"/>
    </edge>
    <edge id="1030" from="19" to="15" priority="3" type="highway.residential" shape="391.37,353.74 401.61,511.08 391.06,511.85 380.56,512.47 370.13,512.77 359.82,512.62 349.65,511.90 339.64,510.54 329.81,508.46 320.16,505.67 310.69,502.17 301.38,498.02 292.21,493.31 283.16,488.14 274.19,482.66 265.25,477.02">
        <lane id="1030_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="292.99" shape="393.49,361.55 403.31,512.56 391.17,513.45 380.63,514.07 370.14,514.37 359.75,514.22 349.48,513.50 339.37,512.11 329.42,510.02 319.66,507.19 310.09,503.65 300.69,499.47 291.45,494.71 282.35,489.52 273.34,484.02 268.86,481.19"/>
    </edge>
    <edge id="1031" from="22" to="23" priority="11" type="highway.secondary" shape="513.41,123.36 512.46,133.83 511.58,144.29 510.83,154.74 510.28,165.17 509.98,175.60 509.97,186.00 510.28,196.39 510.93,206.75 511.90,217.10 513.20,227.42 514.78,237.73 516.61,248.02 518.64,258.30 520.81,268.58 523.05,278.84">
        <lane id="1031_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="151.91" shape="514.61,127.80 514.05,133.97 513.17,144.41 512.43,154.83 511.88,165.24 511.58,175.62 511.57,185.98 511.88,196.31 512.52,206.63 513.49,216.92 514.78,227.20 516.36,237.47 518.19,247.73 520.21,257.98 522.37,268.24 524.61,278.50"/>
    </edge>
    <edge id="1032" from="23" to="24" priority="10" type="highway.tertiary" shape="523.05,278.84 524.75,289.07 526.17,299.28 527.08,309.47 527.29,319.61 526.70,329.70 525.32,339.75 523.25,349.76 520.65,359.74 517.78,369.71">
        <lane id="1032_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="92.75" shape="524.62,278.58 526.33,288.83 527.76,299.10 528.68,309.38 528.89,319.64 528.30,329.86 526.90,340.02 524.81,350.13 522.20,360.17 519.37,369.99"/>
    </edge>
    <edge id="1033" from="24" to="25" priority="11" type="highway.secondary" shape="517.78,369.71 510.81,408.88 508.93,425.51 488.47,506.76">
        <lane id="1033_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="140.26" shape="519.33,370.15 512.39,409.11 510.51,425.79 490.02,507.15"/>
    </edge>

    <tlLogic id="13" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="2" type="static" programID="0" offset="0">
        <phase duration="42" state="rrGGGg"/>
        <phase duration="3"  state="rryyyy"/>
        <phase duration="42" state="GGGrrr"/>
        <phase duration="3"  state="yyyrrr"/>
    </tlLogic>
    <tlLogic id="22" type="static" programID="0" offset="0">
        <phase duration="42" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="42" state="GG"/>
        <phase duration="3"  state="yy"/>
    </tlLogic>
    <tlLogic id="23" type="static" programID="0" offset="0">
        <phase duration="82" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="5"  state="rr"/>
    </tlLogic>
    <tlLogic id="24" type="static" programID="0" offset="0">
        <phase duration="82" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="5"  state="rr"/>
    </tlLogic>

    <junction id="1" type="dead_end" x="18.49" y="2.28" incLanes="-1000_0" intLanes="" shape="18.49,2.28 15.30,2.04 18.49,2.28"/>
    <junction id="11" type="priority" x="282.39" y="28.62" incLanes="-1017_0 -1016_0 -1009_0" intLanes=":11_0_0 :11_1_0 :11_2_0 :11_3_0 :11_4_0 :11_5_0" shape="279.41,35.04 285.81,34.82 286.12,32.72 286.57,31.92 287.22,31.27 288.07,30.79 289.12,30.46 287.79,24.20 285.41,24.70 283.62,25.01 282.14,25.16 280.64,25.17 278.84,25.05 276.41,24.83 275.80,31.20 277.75,31.77 278.45,32.33 278.96,33.05 279.28,33.96">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="12" type="priority" x="284.01" y="124.82" incLanes="-1018_0 1017_0 1010_0 -1019_0" intLanes=":12_0_0 :12_1_0 :12_2_0 :12_3_0 :12_4_0 :12_5_0 :12_6_0 :12_7_0 :12_12_0 :12_9_0 :12_10_0 :12_11_0" shape="290.84,129.77 292.35,123.55 289.56,122.40 288.61,121.57 287.94,120.58 287.55,119.43 287.46,118.10 281.07,117.86 280.45,120.13 279.74,120.96 278.78,121.59 277.55,122.02 276.07,122.26 276.59,128.63 278.77,128.91 279.51,129.41 280.01,130.16 280.28,131.16 280.31,132.40 286.69,132.82 287.27,130.70 287.86,130.06 288.65,129.69 289.65,129.59">
        <request index="0"  response="000100010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="000000000000" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110000" foes="110000110111" cont="1"/>
        <request index="9"  response="000000100000" foes="000000100010" cont="0"/>
        <request index="10" response="000111100000" foes="000111100110" cont="0"/>
        <request index="11" response="000110111000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="13" type="traffic_light" x="285.00" y="227.46" incLanes="-1020_0 1019_0 1012_0 -1021_0" intLanes=":13_0_0 :13_1_0 :13_12_0 :13_3_0 :13_4_0 :13_13_0 :13_6_0 :13_7_0 :13_14_0 :13_9_0 :13_10_0 :13_15_0" shape="291.57,232.64 293.31,226.48 290.54,225.17 289.59,224.25 288.93,223.15 288.56,221.86 288.48,220.40 282.08,220.15 281.52,222.35 280.89,223.11 280.04,223.63 278.95,223.93 277.64,223.99 277.40,230.39 279.57,230.94 280.27,231.55 280.73,232.39 280.93,233.45 280.88,234.75 287.24,235.52 287.93,233.44 288.56,232.82 289.38,232.48 290.38,232.42">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="011100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100111100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="14" type="priority" x="247.19" y="389.75" incLanes="-1023_0 -1022_0 1021_0 1014_0" intLanes=":14_0_0 :14_1_0 :14_2_0 :14_3_0 :14_4_0 :14_12_0 :14_6_0 :14_7_0 :14_8_0 :14_9_0 :14_10_0 :14_11_0" shape="246.99,397.74 252.92,395.32 252.85,392.98 253.53,391.90 254.68,390.89 256.30,389.94 258.40,389.05 256.19,383.04 254.26,383.38 253.72,383.13 253.45,382.58 253.46,381.76 253.76,380.64 247.71,378.53 246.79,380.86 245.80,382.74 244.73,384.15 243.58,385.11 242.37,385.61 241.07,385.65 240.17,391.99 243.04,392.93 244.25,393.76 245.31,394.84 246.23,396.17">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000100000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="000000000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000100010" foes="000000100010" cont="0"/>
        <request index="10" response="000111100110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="15" type="priority" x="265.25" y="477.02" incLanes="1030_0 1023_0 1007_0" intLanes=":15_0_0 :15_1_0 :15_2_0 :15_3_0 :15_4_0 :15_5_0" shape="268.01,482.54 271.42,477.13 269.76,475.98 268.64,474.94 267.92,473.87 267.43,472.63 267.02,471.08 266.54,469.07 260.33,470.65 260.44,472.89 260.09,473.75 259.46,474.44 258.56,474.95 257.39,475.29 258.61,481.57 260.64,481.16 262.22,480.86 263.55,480.78 264.83,480.97 266.25,481.53">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="16" type="priority" x="387.04" y="3.09" incLanes="-1026_0 -1025_0 1016_0" intLanes=":16_0_0 :16_1_0 :16_2_0 :16_3_0 :16_4_0 :16_6_0" shape="386.26,13.06 392.46,11.49 392.35,9.45 392.69,8.84 393.31,8.51 394.19,8.45 395.34,8.66 397.02,2.48 393.30,1.47 390.47,0.78 388.09,0.45 385.71,0.51 382.89,1.00 379.17,1.95 380.88,8.11 383.19,8.19 384.15,8.82 384.98,9.84 385.69,11.25">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="17" type="priority" x="392.78" y="150.89" incLanes="-1027_0 1026_0 1018_0 -1028_0" intLanes=":17_0_0 :17_1_0 :17_2_0 :17_3_0 :17_4_0 :17_5_0 :17_6_0 :17_7_0 :17_8_0 :17_9_0 :17_10_0 :17_12_0" shape="402.35,151.55 400.65,145.39 398.58,145.54 397.92,145.20 397.52,144.58 397.37,143.69 397.47,142.51 391.16,141.43 390.20,144.41 389.47,145.36 388.58,145.96 387.53,146.19 386.31,146.06 384.84,152.29 387.47,153.36 388.39,154.13 389.04,155.07 389.43,156.16 389.56,157.41 395.96,157.43 396.68,154.95 397.57,153.91 398.81,152.99 400.40,152.21">
        <request index="0"  response="000100000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111000000" foes="110111110000" cont="0"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000000" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110100000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="18" type="priority" x="406.71" y="268.86" incLanes="1028_0 1020_0 -1029_0" intLanes=":18_0_0 :18_1_0 :18_2_0 :18_3_0 :18_4_0 :18_5_0" shape="407.65,259.17 401.43,260.68 401.53,262.74 401.17,263.36 400.54,263.73 399.65,263.82 398.48,263.65 397.03,269.89 400.20,271.08 401.23,271.90 401.89,272.85 402.17,273.94 402.07,275.17 408.32,276.53 409.06,272.88 409.42,270.13 409.45,267.83 409.15,265.53 408.54,262.80">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="19" type="priority" x="391.37" y="353.74" incLanes="1024_0 1029_0 1022_0" intLanes=":19_0_0 :19_1_0 :19_2_0 :19_3_0 :19_4_0 :19_5_0" shape="388.70,361.86 395.08,361.45 394.89,358.62 394.76,356.52 394.73,354.79 394.81,353.06 395.03,350.98 395.41,348.17 389.08,347.25 388.14,349.63 387.24,350.61 386.07,351.46 384.62,352.18 382.88,352.76 384.58,358.93 386.75,358.79 387.54,359.13 388.12,359.76 388.51,360.67">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="2" type="traffic_light" x="33.31" y="126.75" incLanes="-1001_0 1000_0 -1002_0" intLanes=":2_0_0 :2_1_0 :2_2_0 :2_3_0 :2_4_0 :2_6_0" shape="38.53,130.22 38.86,123.83 36.99,123.42 36.25,122.99 35.63,122.42 35.13,121.69 34.76,120.81 28.67,122.78 29.47,125.70 29.55,126.79 29.41,127.87 29.06,129.14 28.51,130.77 34.55,132.89 35.43,131.34 36.04,130.81 36.76,130.45 37.59,130.25">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="21" type="dead_end" x="523.96" y="0.00" incLanes="1025_0" intLanes="" shape="523.96,0.00 522.98,-3.05 523.96,0.00"/>
    <junction id="22" type="traffic_light" x="513.41" y="123.36" incLanes="1027_0 -1031_0" intLanes=":22_0_0 :22_1_0" shape="508.54,121.10 509.83,127.37 516.20,127.95 516.21,125.37 515.70,123.37 514.68,121.94 513.15,121.09 511.10,120.81">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="23" type="traffic_light" x="523.05" y="278.84" incLanes="-1032_0 1031_0" intLanes=":23_0_0 :23_1_0" shape="519.90,279.46 526.22,278.41 526.15,278.08 519.90,279.44">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="24" type="traffic_light" x="517.78" y="369.71" incLanes="1032_0 -1033_0" intLanes=":24_0_0 :24_1_0" shape="520.90,370.43 514.75,368.66 514.69,368.90 514.67,368.98 514.65,369.07 514.60,369.31">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="25" type="dead_end" x="488.47" y="506.76" incLanes="1033_0" intLanes="" shape="488.47,506.76 491.57,507.54 488.47,506.76"/>
    <junction id="3" type="priority" x="0.00" y="256.36" incLanes="-1004_0 -1003_0 1002_0" intLanes=":3_0_0 :3_1_0 :3_2_0 :3_3_0 :3_4_0 :3_5_0" shape="-2.72,264.04 3.67,263.63 4.04,261.43 4.63,260.67 5.50,260.13 6.63,259.83 8.04,259.75 8.20,253.35 6.09,252.87 5.47,252.32 5.12,251.56 5.06,250.59 5.28,249.41 -0.88,247.67 -1.83,251.07 -2.46,253.61 -2.83,255.74 -2.97,257.90 -2.92,260.52">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="4" type="priority" x="7.46" y="384.45" incLanes="-1006_0 -1005_0 1004_0" intLanes=":4_0_0 :4_6_0 :4_2_0 :4_3_0 :4_4_0 :4_5_0" shape="7.58,392.56 13.42,389.95 13.03,387.74 13.35,386.80 14.02,385.97 15.04,385.25 16.41,384.65 14.25,378.62 12.14,378.92 11.39,378.63 10.84,378.04 10.49,377.15 10.34,375.97 3.94,376.21 4.08,379.80 4.27,382.47 4.60,384.66 5.19,386.78 6.14,389.28">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="5" type="priority" x="34.96" y="479.24" incLanes="-1015_0 1006_0" intLanes=":5_0_0 :5_1_0" shape="36.05,482.89 37.84,476.74 31.50,477.66 32.27,480.06 32.93,481.01 33.78,481.80 34.82,482.42">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="7" type="priority" x="149.39" y="135.82" incLanes="-1010_0 -1008_0 1001_0 -1011_0" intLanes=":7_0_0 :7_1_0 :7_12_0 :7_3_0 :7_4_0 :7_5_0 :7_6_0 :7_7_0 :7_13_0 :7_9_0 :7_10_0 :7_11_0" shape="156.61,138.44 156.09,132.06 153.78,131.59 152.88,130.84 152.15,129.74 151.60,128.30 151.22,126.52 144.89,127.47 144.79,129.55 144.37,130.18 143.71,130.52 142.79,130.58 141.63,130.37 139.93,136.54 142.99,137.84 143.97,138.69 144.59,139.66 144.85,140.77 144.75,142.01 151.00,143.38 152.07,140.80 152.90,139.86 153.94,139.16 155.17,138.68">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000111000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="8" type="priority" x="122.94" y="255.89" incLanes="-1012_0 1011_0 1003_0 -1013_0" intLanes=":8_0_0 :8_1_0 :8_2_0 :8_3_0 :8_4_0 :8_5_0 :8_6_0 :8_7_0 :8_12_0 :8_9_0 :8_10_0 :8_11_0" shape="133.48,255.08 131.08,249.15 129.12,249.55 128.52,249.29 128.17,248.74 128.07,247.89 128.23,246.74 121.98,245.36 121.32,247.72 120.45,249.69 119.37,251.27 118.08,252.47 116.58,253.29 114.88,253.72 115.71,260.07 117.91,260.22 118.67,260.67 119.20,261.38 119.52,262.34 119.60,263.54 126.00,263.66 126.88,260.22 127.92,258.72 129.37,257.36 131.22,256.15">
        <request index="0"  response="000100010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="000000000000" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110000" foes="110000110011" cont="1"/>
        <request index="9"  response="000000100000" foes="000000100010" cont="0"/>
        <request index="10" response="000111100000" foes="000111100110" cont="0"/>
        <request index="11" response="000110111000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="9" type="priority" x="132.46" y="339.78" incLanes="-1014_0 1013_0 1005_0" intLanes=":9_0_0 :9_1_0 :9_2_0 :9_3_0 :9_4_0 :9_6_0" shape="134.66,345.68 138.68,340.70 137.16,339.41 136.11,338.32 135.40,337.29 134.90,336.11 134.48,334.64 133.99,332.68 127.78,334.22 127.89,336.31 127.58,337.17 127.04,337.89 126.26,338.49 125.24,338.96 127.40,344.98 130.18,344.36 131.43,344.36 132.60,344.59 133.67,345.02">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>

    <junction id=":12_12_0" type="internal" x="278.84" y="124.02" incLanes=":12_8_0 1017_0" intLanes=":12_0_0 :12_1_0 :12_4_0 :12_5_0 :12_10_0 :12_11_0"/>
    <junction id=":13_12_0" type="internal" x="288.24" y="229.50" incLanes=":13_2_0 1012_0" intLanes=":13_4_0 :13_5_0 :13_6_0 :13_7_0 :13_10_0 :13_11_0"/>
    <junction id=":13_13_0" type="internal" x="285.90" y="224.55" incLanes=":13_5_0 -1021_0" intLanes=":13_1_0 :13_2_0 :13_7_0 :13_8_0 :13_9_0 :13_10_0"/>
    <junction id=":13_14_0" type="internal" x="281.82" y="226.52" incLanes=":13_8_0 -1020_0" intLanes=":13_0_0 :13_1_0 :13_4_0 :13_5_0 :13_10_0 :13_11_0"/>
    <junction id=":13_15_0" type="internal" x="283.50" y="231.17" incLanes=":13_11_0 1019_0" intLanes=":13_1_0 :13_2_0 :13_3_0 :13_4_0 :13_7_0 :13_8_0"/>
    <junction id=":14_12_0" type="internal" x="254.76" y="388.27" incLanes=":14_5_0 -1023_0" intLanes=":14_1_0 :14_2_0 :14_7_0 :14_8_0 :14_9_0 :14_10_0"/>
    <junction id=":16_6_0" type="internal" x="384.01" y="3.31" incLanes=":16_5_0 -1025_0" intLanes=":16_1_0 :16_2_0 :16_3_0"/>
    <junction id=":17_12_0" type="internal" x="391.55" y="155.19" incLanes=":17_11_0 1018_0" intLanes=":17_1_0 :17_2_0 :17_3_0 :17_4_0 :17_7_0 :17_8_0"/>
    <junction id=":2_6_0" type="internal" x="31.59" y="128.40" incLanes=":2_5_0 1000_0" intLanes=":2_1_0 :2_2_0 :2_3_0"/>
    <junction id=":4_6_0" type="internal" x="8.07" y="387.59" incLanes=":4_1_0 1004_0" intLanes=":4_3_0 :4_4_0 :4_5_0"/>
    <junction id=":7_12_0" type="internal" x="152.37" y="136.32" incLanes=":7_2_0 1001_0" intLanes=":7_4_0 :7_5_0 :7_6_0 :7_7_0 :7_10_0 :7_11_0"/>
    <junction id=":7_13_0" type="internal" x="145.31" y="133.57" incLanes=":7_8_0 -1010_0" intLanes=":7_0_0 :7_1_0 :7_4_0 :7_5_0 :7_10_0 :7_11_0"/>
    <junction id=":8_12_0" type="internal" x="117.44" y="255.34" incLanes=":8_8_0 1011_0" intLanes=":8_0_0 :8_1_0 :8_4_0 :8_5_0 :8_10_0 :8_11_0"/>
    <junction id=":9_6_0" type="internal" x="128.65" y="339.74" incLanes=":9_5_0 1013_0" intLanes=":9_1_0 :9_2_0 :9_3_0"/>

    <connection from="-1001" to="1002" fromLane="0" toLane="0" via=":2_0_0" tl="2" linkIndex="0" dir="r" state="o"/>
    <connection from="-1001" to="-1000" fromLane="0" toLane="0" via=":2_1_0" tl="2" linkIndex="1" dir="l" state="o"/>
    <connection from="-1002" to="-1000" fromLane="0" toLane="0" via=":2_4_0" tl="2" linkIndex="4" dir="s" state="O"/>
    <connection from="-1002" to="1001" fromLane="0" toLane="0" via=":2_5_0" tl="2" linkIndex="5" dir="l" state="o"/>
    <connection from="-1003" to="1004" fromLane="0" toLane="0" via=":3_2_0" dir="r" state="M"/>
    <connection from="-1003" to="-1002" fromLane="0" toLane="0" via=":3_3_0" dir="l" state="M"/>
    <connection from="-1004" to="-1002" fromLane="0" toLane="0" via=":3_0_0" dir="s" state="m"/>
    <connection from="-1004" to="1003" fromLane="0" toLane="0" via=":3_1_0" dir="l" state="m"/>
    <connection from="-1005" to="1006" fromLane="0" toLane="0" via=":4_2_0" dir="r" state="m"/>
    <connection from="-1005" to="-1004" fromLane="0" toLane="0" via=":4_3_0" dir="l" state="m"/>
    <connection from="-1006" to="-1004" fromLane="0" toLane="0" via=":4_0_0" dir="s" state="M"/>
    <connection from="-1006" to="1005" fromLane="0" toLane="0" via=":4_1_0" dir="l" state="m"/>
    <connection from="-1008" to="1010" fromLane="0" toLane="0" via=":7_3_0" dir="r" state="m"/>
    <connection from="-1008" to="1011" fromLane="0" toLane="0" via=":7_4_0" dir="s" state="m"/>
    <connection from="-1008" to="-1001" fromLane="0" toLane="0" via=":7_5_0" dir="l" state="m"/>
    <connection from="-1009" to="1016" fromLane="0" toLane="0" via=":11_4_0" dir="s" state="m"/>
    <connection from="-1009" to="1017" fromLane="0" toLane="0" via=":11_5_0" dir="l" state="m"/>
    <connection from="-1010" to="1011" fromLane="0" toLane="0" via=":7_0_0" dir="r" state="M"/>
    <connection from="-1010" to="-1001" fromLane="0" toLane="0" via=":7_1_0" dir="s" state="M"/>
    <connection from="-1010" to="-1009" fromLane="0" toLane="0" via=":7_2_0" dir="l" state="m"/>
    <connection from="-1011" to="-1001" fromLane="0" toLane="0" via=":7_9_0" dir="r" state="m"/>
    <connection from="-1011" to="-1009" fromLane="0" toLane="0" via=":7_10_0" dir="s" state="m"/>
    <connection from="-1011" to="1010" fromLane="0" toLane="0" via=":7_11_0" dir="l" state="m"/>
    <connection from="-1012" to="1013" fromLane="0" toLane="0" via=":8_0_0" dir="r" state="m"/>
    <connection from="-1012" to="-1003" fromLane="0" toLane="0" via=":8_1_0" dir="s" state="m"/>
    <connection from="-1012" to="-1011" fromLane="0" toLane="0" via=":8_2_0" dir="l" state="m"/>
    <connection from="-1013" to="-1003" fromLane="0" toLane="0" via=":8_9_0" dir="r" state="m"/>
    <connection from="-1013" to="-1011" fromLane="0" toLane="0" via=":8_10_0" dir="s" state="m"/>
    <connection from="-1013" to="1012" fromLane="0" toLane="0" via=":8_11_0" dir="l" state="m"/>
    <connection from="-1014" to="-1005" fromLane="0" toLane="0" via=":9_0_0" dir="r" state="m"/>
    <connection from="-1014" to="-1013" fromLane="0" toLane="0" via=":9_1_0" dir="s" state="m"/>
    <connection from="-1015" to="-1006" fromLane="0" toLane="0" via=":5_0_0" dir="l" state="M"/>
    <connection from="-1016" to="1017" fromLane="0" toLane="0" via=":11_2_0" dir="r" state="M"/>
    <connection from="-1016" to="-1008" fromLane="0" toLane="0" via=":11_3_0" dir="s" state="m"/>
    <connection from="-1017" to="-1008" fromLane="0" toLane="0" via=":11_0_0" dir="r" state="M"/>
    <connection from="-1017" to="1016" fromLane="0" toLane="0" via=":11_1_0" dir="l" state="M"/>
    <connection from="-1018" to="1019" fromLane="0" toLane="0" via=":12_0_0" dir="r" state="m"/>
    <connection from="-1018" to="-1010" fromLane="0" toLane="0" via=":12_1_0" dir="s" state="m"/>
    <connection from="-1018" to="-1017" fromLane="0" toLane="0" via=":12_2_0" dir="l" state="m"/>
    <connection from="-1019" to="-1010" fromLane="0" toLane="0" via=":12_9_0" dir="r" state="m"/>
    <connection from="-1019" to="-1017" fromLane="0" toLane="0" via=":12_10_0" dir="s" state="m"/>
    <connection from="-1019" to="1018" fromLane="0" toLane="0" via=":12_11_0" dir="l" state="m"/>
    <connection from="-1020" to="1021" fromLane="0" toLane="0" via=":13_0_0" tl="13" linkIndex="0" dir="r" state="o"/>
    <connection from="-1020" to="-1012" fromLane="0" toLane="0" via=":13_1_0" tl="13" linkIndex="1" dir="s" state="o"/>
    <connection from="-1020" to="-1019" fromLane="0" toLane="0" via=":13_2_0" tl="13" linkIndex="2" dir="l" state="o"/>
    <connection from="-1021" to="-1012" fromLane="0" toLane="0" via=":13_9_0" tl="13" linkIndex="9" dir="r" state="O"/>
    <connection from="-1021" to="-1019" fromLane="0" toLane="0" via=":13_10_0" tl="13" linkIndex="10" dir="s" state="O"/>
    <connection from="-1021" to="1020" fromLane="0" toLane="0" via=":13_11_0" tl="13" linkIndex="11" dir="l" state="o"/>
    <connection from="-1022" to="1023" fromLane="0" toLane="0" via=":14_3_0" dir="r" state="M"/>
    <connection from="-1022" to="-1014" fromLane="0" toLane="0" via=":14_4_0" dir="s" state="m"/>
    <connection from="-1022" to="-1021" fromLane="0" toLane="0" via=":14_5_0" dir="l" state="m"/>
    <connection from="-1023" to="-1014" fromLane="0" toLane="0" via=":14_0_0" dir="r" state="M"/>
    <connection from="-1023" to="-1021" fromLane="0" toLane="0" via=":14_1_0" dir="s" state="M"/>
    <connection from="-1023" to="1022" fromLane="0" toLane="0" via=":14_2_0" dir="l" state="m"/>
    <connection from="-1025" to="1026" fromLane="0" toLane="0" via=":16_2_0" dir="r" state="M"/>
    <connection from="-1025" to="-1016" fromLane="0" toLane="0" via=":16_3_0" dir="s" state="M"/>
    <connection from="-1026" to="-1016" fromLane="0" toLane="0" via=":16_0_0" dir="r" state="m"/>
    <connection from="-1026" to="1025" fromLane="0" toLane="0" via=":16_1_0" dir="l" state="m"/>
    <connection from="-1027" to="1028" fromLane="0" toLane="0" via=":17_0_0" dir="r" state="m"/>
    <connection from="-1027" to="-1018" fromLane="0" toLane="0" via=":17_1_0" dir="s" state="m"/>
    <connection from="-1027" to="-1026" fromLane="0" toLane="0" via=":17_2_0" dir="l" state="m"/>
    <connection from="-1028" to="-1018" fromLane="0" toLane="0" via=":17_9_0" dir="r" state="M"/>
    <connection from="-1028" to="-1026" fromLane="0" toLane="0" via=":17_10_0" dir="s" state="m"/>
    <connection from="-1028" to="1027" fromLane="0" toLane="0" via=":17_11_0" dir="l" state="m"/>
    <connection from="-1029" to="-1020" fromLane="0" toLane="0" via=":18_4_0" dir="r" state="M"/>
    <connection from="-1029" to="-1028" fromLane="0" toLane="0" via=":18_5_0" dir="s" state="m"/>
    <connection from="-1031" to="-1027" fromLane="0" toLane="0" via=":22_1_0" tl="22" linkIndex="1" dir="r" state="O"/>
    <connection from="-1032" to="-1031" fromLane="0" toLane="0" via=":23_0_0" tl="23" linkIndex="0" dir="s" state="O"/>
    <connection from="-1033" to="-1032" fromLane="0" toLane="0" via=":24_1_0" tl="24" linkIndex="1" dir="s" state="O"/>
    <connection from="1000" to="1001" fromLane="0" toLane="0" via=":2_2_0" tl="2" linkIndex="2" dir="r" state="O"/>
    <connection from="1000" to="1002" fromLane="0" toLane="0" via=":2_3_0" tl="2" linkIndex="3" dir="s" state="O"/>
    <connection from="1001" to="-1009" fromLane="0" toLane="0" via=":7_6_0" dir="r" state="M"/>
    <connection from="1001" to="1010" fromLane="0" toLane="0" via=":7_7_0" dir="s" state="M"/>
    <connection from="1001" to="1011" fromLane="0" toLane="0" via=":7_8_0" dir="l" state="m"/>
    <connection from="1002" to="1003" fromLane="0" toLane="0" via=":3_4_0" dir="r" state="M"/>
    <connection from="1002" to="1004" fromLane="0" toLane="0" via=":3_5_0" dir="s" state="m"/>
    <connection from="1003" to="-1011" fromLane="0" toLane="0" via=":8_6_0" dir="r" state="M"/>
    <connection from="1003" to="1012" fromLane="0" toLane="0" via=":8_7_0" dir="s" state="m"/>
    <connection from="1003" to="1013" fromLane="0" toLane="0" via=":8_8_0" dir="l" state="m"/>
    <connection from="1004" to="1005" fromLane="0" toLane="0" via=":4_4_0" dir="r" state="M"/>
    <connection from="1004" to="1006" fromLane="0" toLane="0" via=":4_5_0" dir="s" state="M"/>
    <connection from="1005" to="-1013" fromLane="0" toLane="0" via=":9_4_0" dir="r" state="M"/>
    <connection from="1005" to="1014" fromLane="0" toLane="0" via=":9_5_0" dir="l" state="m"/>
    <connection from="1006" to="1007" fromLane="0" toLane="0" via=":5_1_0" dir="r" state="M"/>
    <connection from="1007" to="-1023" fromLane="0" toLane="0" via=":15_4_0" dir="r" state="M"/>
    <connection from="1007" to="1024" fromLane="0" toLane="0" via=":15_5_0" dir="s" state="m"/>
    <connection from="1010" to="-1017" fromLane="0" toLane="0" via=":12_6_0" dir="r" state="M"/>
    <connection from="1010" to="1018" fromLane="0" toLane="0" via=":12_7_0" dir="s" state="m"/>
    <connection from="1010" to="1019" fromLane="0" toLane="0" via=":12_8_0" dir="l" state="m"/>
    <connection from="1011" to="1012" fromLane="0" toLane="0" via=":8_3_0" dir="r" state="M"/>
    <connection from="1011" to="1013" fromLane="0" toLane="0" via=":8_4_0" dir="s" state="M"/>
    <connection from="1011" to="-1003" fromLane="0" toLane="0" via=":8_5_0" dir="l" state="M"/>
    <connection from="1012" to="-1019" fromLane="0" toLane="0" via=":13_6_0" tl="13" linkIndex="6" dir="r" state="o"/>
    <connection from="1012" to="1020" fromLane="0" toLane="0" via=":13_7_0" tl="13" linkIndex="7" dir="s" state="o"/>
    <connection from="1012" to="1021" fromLane="0" toLane="0" via=":13_8_0" tl="13" linkIndex="8" dir="l" state="o"/>
    <connection from="1013" to="1014" fromLane="0" toLane="0" via=":9_2_0" dir="s" state="M"/>
    <connection from="1013" to="-1005" fromLane="0" toLane="0" via=":9_3_0" dir="l" state="M"/>
    <connection from="1014" to="-1021" fromLane="0" toLane="0" via=":14_9_0" dir="r" state="m"/>
    <connection from="1014" to="1022" fromLane="0" toLane="0" via=":14_10_0" dir="s" state="m"/>
    <connection from="1014" to="1023" fromLane="0" toLane="0" via=":14_11_0" dir="l" state="m"/>
    <connection from="1016" to="1025" fromLane="0" toLane="0" via=":16_4_0" dir="s" state="M"/>
    <connection from="1016" to="1026" fromLane="0" toLane="0" via=":16_5_0" dir="l" state="m"/>
    <connection from="1017" to="1018" fromLane="0" toLane="0" via=":12_3_0" dir="r" state="M"/>
    <connection from="1017" to="1019" fromLane="0" toLane="0" via=":12_4_0" dir="s" state="M"/>
    <connection from="1017" to="-1010" fromLane="0" toLane="0" via=":12_5_0" dir="l" state="M"/>
    <connection from="1018" to="-1026" fromLane="0" toLane="0" via=":17_6_0" dir="r" state="M"/>
    <connection from="1018" to="1027" fromLane="0" toLane="0" via=":17_7_0" dir="s" state="M"/>
    <connection from="1018" to="1028" fromLane="0" toLane="0" via=":17_8_0" dir="l" state="M"/>
    <connection from="1019" to="1020" fromLane="0" toLane="0" via=":13_3_0" tl="13" linkIndex="3" dir="r" state="O"/>
    <connection from="1019" to="1021" fromLane="0" toLane="0" via=":13_4_0" tl="13" linkIndex="4" dir="s" state="O"/>
    <connection from="1019" to="-1012" fromLane="0" toLane="0" via=":13_5_0" tl="13" linkIndex="5" dir="l" state="o"/>
    <connection from="1020" to="-1028" fromLane="0" toLane="0" via=":18_2_0" dir="r" state="M"/>
    <connection from="1020" to="1029" fromLane="0" toLane="0" via=":18_3_0" dir="l" state="M"/>
    <connection from="1021" to="1022" fromLane="0" toLane="0" via=":14_6_0" dir="r" state="m"/>
    <connection from="1021" to="1023" fromLane="0" toLane="0" via=":14_7_0" dir="s" state="m"/>
    <connection from="1021" to="-1014" fromLane="0" toLane="0" via=":14_8_0" dir="l" state="m"/>
    <connection from="1022" to="-1029" fromLane="0" toLane="0" via=":19_4_0" dir="r" state="M"/>
    <connection from="1022" to="1030" fromLane="0" toLane="0" via=":19_5_0" dir="l" state="M"/>
    <connection from="1023" to="1024" fromLane="0" toLane="0" via=":15_2_0" dir="s" state="M"/>
    <connection from="1023" to="-1015" fromLane="0" toLane="0" via=":15_3_0" dir="l" state="M"/>
    <connection from="1024" to="-1022" fromLane="0" toLane="0" via=":19_0_0" dir="r" state="M"/>
    <connection from="1024" to="-1029" fromLane="0" toLane="0" via=":19_1_0" dir="s" state="m"/>
    <connection from="1026" to="1027" fromLane="0" toLane="0" via=":17_3_0" dir="r" state="m"/>
    <connection from="1026" to="1028" fromLane="0" toLane="0" via=":17_4_0" dir="s" state="m"/>
    <connection from="1026" to="-1018" fromLane="0" toLane="0" via=":17_5_0" dir="l" state="m"/>
    <connection from="1027" to="1031" fromLane="0" toLane="0" via=":22_0_0" tl="22" linkIndex="0" dir="l" state="O"/>
    <connection from="1028" to="1029" fromLane="0" toLane="0" via=":18_0_0" dir="s" state="m"/>
    <connection from="1028" to="-1020" fromLane="0" toLane="0" via=":18_1_0" dir="l" state="m"/>
    <connection from="1029" to="1030" fromLane="0" toLane="0" via=":19_2_0" dir="s" state="m"/>
    <connection from="1029" to="-1022" fromLane="0" toLane="0" via=":19_3_0" dir="l" state="m"/>
    <connection from="1030" to="-1015" fromLane="0" toLane="0" via=":15_0_0" dir="R" state="m"/>
    <connection from="1030" to="-1023" fromLane="0" toLane="0" via=":15_1_0" dir="s" state="m"/>
    <connection from="1031" to="1032" fromLane="0" toLane="0" via=":23_1_0" tl="23" linkIndex="1" dir="s" state="O"/>
    <connection from="1032" to="1033" fromLane="0" toLane="0" via=":24_0_0" tl="24" linkIndex="0" dir="s" state="O"/>

    <connection from=":11_0" to="-1008" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11_1" to="1016" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11_2" to="1017" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11_3" to="-1008" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_4" to="1016" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_5" to="1017" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":12_0" to="1019" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12_1" to="-1010" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_2" to="-1017" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":12_3" to="1018" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12_4" to="1019" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_5" to="-1010" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":12_6" to="-1017" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12_7" to="1018" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_8" to="1019" fromLane="0" toLane="0" via=":12_12_0" dir="l" state="m"/>
    <connection from=":12_12" to="1019" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":12_9" to="-1010" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12_10" to="-1017" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_11" to="1018" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13_0" to="1021" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13_1" to="-1012" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_2" to="-1019" fromLane="0" toLane="0" via=":13_12_0" dir="l" state="m"/>
    <connection from=":13_12" to="-1019" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13_3" to="1020" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13_4" to="1021" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_5" to="-1012" fromLane="0" toLane="0" via=":13_13_0" dir="l" state="m"/>
    <connection from=":13_13" to="-1012" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13_6" to="-1019" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13_7" to="1020" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_8" to="1021" fromLane="0" toLane="0" via=":13_14_0" dir="l" state="m"/>
    <connection from=":13_14" to="1021" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13_9" to="-1012" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13_10" to="-1019" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_11" to="1020" fromLane="0" toLane="0" via=":13_15_0" dir="l" state="m"/>
    <connection from=":13_15" to="1020" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":14_0" to="-1014" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14_1" to="-1021" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_2" to="1022" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":14_3" to="1023" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14_4" to="-1014" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_5" to="-1021" fromLane="0" toLane="0" via=":14_12_0" dir="l" state="m"/>
    <connection from=":14_12" to="-1021" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":14_6" to="1022" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14_7" to="1023" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_8" to="-1014" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":14_9" to="-1021" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14_10" to="1022" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_11" to="1023" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":15_0" to="-1015" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":15_1" to="-1023" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15_2" to="1024" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15_3" to="-1015" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":15_4" to="-1023" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15_5" to="1024" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_0" to="-1016" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_1" to="1025" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":16_2" to="1026" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_3" to="-1016" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_4" to="1025" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_5" to="1026" fromLane="0" toLane="0" via=":16_6_0" dir="l" state="m"/>
    <connection from=":16_6" to="1026" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":17_0" to="1028" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":17_1" to="-1018" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_2" to="-1026" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":17_3" to="1027" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":17_4" to="1028" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_5" to="-1018" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":17_6" to="-1026" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":17_7" to="1027" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_8" to="1028" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":17_9" to="-1018" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":17_10" to="-1026" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_11" to="1027" fromLane="0" toLane="0" via=":17_12_0" dir="l" state="m"/>
    <connection from=":17_12" to="1027" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":18_0" to="1029" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":18_1" to="-1020" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":18_2" to="-1028" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":18_3" to="1029" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":18_4" to="-1020" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":18_5" to="-1028" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_0" to="-1022" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_1" to="-1029" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_2" to="1030" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_3" to="-1022" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":19_4" to="-1029" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_5" to="1030" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_0" to="1002" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_1" to="-1000" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_2" to="1001" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_3" to="1002" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_4" to="-1000" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_5" to="1001" fromLane="0" toLane="0" via=":2_6_0" dir="l" state="m"/>
    <connection from=":2_6" to="1001" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":22_0" to="1031" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":22_1" to="-1027" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":23_0" to="-1031" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23_1" to="1032" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24_0" to="1033" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24_1" to="-1032" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_0" to="-1002" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_1" to="1003" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3_2" to="1004" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3_3" to="-1002" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3_4" to="1003" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3_5" to="1004" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_0" to="-1004" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_1" to="1005" fromLane="0" toLane="0" via=":4_6_0" dir="l" state="m"/>
    <connection from=":4_6" to="1005" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_2" to="1006" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_3" to="-1004" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_4" to="1005" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_5" to="1006" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5_0" to="-1006" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5_1" to="1007" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":7_0" to="1011" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":7_1" to="-1001" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_2" to="-1009" fromLane="0" toLane="0" via=":7_12_0" dir="l" state="m"/>
    <connection from=":7_12" to="-1009" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":7_3" to="1010" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":7_4" to="1011" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_5" to="-1001" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":7_6" to="-1009" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":7_7" to="1010" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_8" to="1011" fromLane="0" toLane="0" via=":7_13_0" dir="l" state="m"/>
    <connection from=":7_13" to="1011" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":7_9" to="-1001" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":7_10" to="-1009" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_11" to="1010" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":8_0" to="1013" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_1" to="-1003" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_2" to="-1011" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":8_3" to="1012" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_4" to="1013" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_5" to="-1003" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":8_6" to="-1011" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_7" to="1012" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_8" to="1013" fromLane="0" toLane="0" via=":8_12_0" dir="l" state="m"/>
    <connection from=":8_12" to="1013" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":8_9" to="-1003" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_10" to="-1011" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_11" to="1012" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9_0" to="-1005" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9_1" to="-1013" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_2" to="1014" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_3" to="-1005" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9_4" to="-1013" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9_5" to="1014" fromLane="0" toLane="0" via=":9_6_0" dir="l" state="m"/>
    <connection from=":9_6" to="1014" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
