<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16 14:37:41 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <osm-files value="city_b.osm"/>
    </input>

    <output>
        <output-file value="city_b.net.xml"/>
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

    <location netOffset="-683616.08,-4929993.02" convBoundary="0.00,0.00,519.79,521.71" origBoundary="11.309738,44.499837,11.316309,44.504533" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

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

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="4.07" length="1.51" shape="48.85,35.78 48.48,35.91 48.18,36.11 47.93,36.38 47.74,36.73"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.40" length="4.54" shape="44.79,35.50 45.35,34.47 46.09,33.66 47.01,33.06 48.12,32.67"/>
    </edge>
    <edge id=":10_0" function="internal">
        <lane id=":10_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="0.30" shape="135.17,482.98 135.08,482.98 135.02,482.99 134.96,483.00 134.87,483.02"/>
    </edge>
    <edge id=":10_1" function="internal">
        <lane id=":10_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="0.89" shape="134.13,479.91 134.39,479.85 134.57,479.81 134.75,479.80 135.01,479.78"/>
    </edge>
    <edge id=":11_0" function="internal">
        <lane id=":11_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="5.53" length="9.47" shape="257.52,10.80 256.60,8.00 255.27,6.81 253.53,7.23 251.38,9.25"/>
    </edge>
    <edge id=":11_1" function="internal">
        <lane id=":11_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.68" length="17.46" shape="257.52,10.80 257.09,5.30 258.39,1.79 261.43,0.26 266.20,0.72"/>
    </edge>
    <edge id=":11_2" function="internal">
        <lane id=":11_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.06" length="10.34" shape="265.40,3.82 262.73,3.60 261.05,4.59 260.36,6.78 260.66,10.17"/>
    </edge>
    <edge id=":11_3" function="internal">
        <lane id=":11_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="10.26" length="15.92" shape="265.40,3.82 261.59,3.40 257.98,4.17 254.58,6.12 251.38,9.25"/>
    </edge>
    <edge id=":11_4" function="internal">
        <lane id=":11_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="19.55" shape="248.92,7.20 252.81,3.42 256.98,1.08 261.45,0.18 266.20,0.72"/>
    </edge>
    <edge id=":11_5" function="internal">
        <lane id=":11_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.38" length="18.10" shape="248.92,7.20 253.02,3.34 256.35,2.55 258.89,4.82 260.66,10.17"/>
    </edge>
    <edge id=":12_0" function="internal">
        <lane id=":12_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.50" length="9.03" shape="293.66,149.80 291.20,149.98 289.38,150.90 288.21,152.57 287.68,154.99"/>
    </edge>
    <edge id=":12_1" function="internal">
        <lane id=":12_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="16.77" shape="293.66,149.80 289.67,149.35 285.37,148.60 281.11,147.65 277.22,146.60"/>
    </edge>
    <edge id=":12_2" function="internal">
        <lane id=":12_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.54" length="4.25" shape="293.66,149.80 289.86,148.89 289.59,148.70"/>
    </edge>
    <edge id=":12_12" function="internal">
        <lane id=":12_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.54" length="12.12" shape="289.59,148.70 286.85,146.77 284.63,143.44 283.20,138.89"/>
    </edge>
    <edge id=":12_3" function="internal">
        <lane id=":12_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.29" length="12.17" shape="286.33,138.26 287.40,141.75 289.02,144.31 291.18,145.93 293.89,146.61"/>
    </edge>
    <edge id=":12_4" function="internal">
        <lane id=":12_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="16.82" shape="286.33,138.26 287.01,142.24 287.51,146.59 287.76,150.96 287.68,154.99"/>
    </edge>
    <edge id=":12_5" function="internal">
        <lane id=":12_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.42" length="5.12" shape="286.33,138.26 286.65,143.18 286.56,143.35"/>
    </edge>
    <edge id=":12_13" function="internal">
        <lane id=":12_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.42" length="11.41" shape="286.56,143.35 285.23,146.20 282.09,147.35 277.22,146.60"/>
    </edge>
    <edge id=":12_6" function="internal">
        <lane id=":12_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="5.71" length="9.20" shape="278.13,143.53 280.83,143.95 282.58,143.31 283.37,141.63 283.20,138.89"/>
    </edge>
    <edge id=":12_7" function="internal">
        <lane id=":12_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="16.09" shape="278.13,143.53 281.91,144.56 285.94,145.47 290.00,146.18 293.89,146.61"/>
    </edge>
    <edge id=":12_8" function="internal">
        <lane id=":12_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.77" shape="278.13,143.53 282.53,145.37"/>
    </edge>
    <edge id=":12_14" function="internal">
        <lane id=":12_14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.51" shape="282.53,145.37 285.59,147.89 287.31,151.10 287.68,154.99"/>
    </edge>
    <edge id=":12_9" function="internal">
        <lane id=":12_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.02" length="11.91" shape="284.49,154.77 284.19,152.04 282.88,149.77 280.56,147.96 277.22,146.60"/>
    </edge>
    <edge id=":12_10" function="internal">
        <lane id=":12_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="15.97" shape="284.49,154.77 284.58,150.87 284.34,146.80 283.86,142.74 283.20,138.89"/>
    </edge>
    <edge id=":12_11" function="internal">
        <lane id=":12_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.00" length="3.71" shape="284.49,154.77 285.27,151.14"/>
    </edge>
    <edge id=":12_15" function="internal">
        <lane id=":12_15_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.00" length="10.49" shape="285.27,151.14 285.31,150.96 287.15,148.33 290.01,146.88 293.89,146.61"/>
    </edge>
    <edge id=":13_0" function="internal">
        <lane id=":13_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="15.16" shape="279.88,266.17 279.54,269.93 279.04,273.71 278.39,277.46 277.61,281.15"/>
    </edge>
    <edge id=":13_1" function="internal">
        <lane id=":13_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.86" length="14.52" shape="279.88,266.17 279.03,270.11 277.11,272.72 274.14,274.00 270.12,273.95"/>
    </edge>
    <edge id=":13_2" function="internal">
        <lane id=":13_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.33" length="9.04" shape="270.61,270.79 273.12,270.82 274.97,270.02 276.15,268.40 276.69,265.95"/>
    </edge>
    <edge id=":13_3" function="internal">
        <lane id=":13_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.88" length="14.51" shape="270.61,270.79 274.46,271.97 276.91,274.09 277.96,277.15 277.61,281.15"/>
    </edge>
    <edge id=":13_4" function="internal">
        <lane id=":13_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.35" length="9.06" shape="274.49,280.41 274.71,277.92 274.05,276.01 272.52,274.69 270.12,273.95"/>
    </edge>
    <edge id=":13_5" function="internal">
        <lane id=":13_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.65" shape="274.49,280.41 275.27,276.80 275.89,273.23 276.36,269.63 276.69,265.95"/>
    </edge>
    <edge id=":14_0" function="internal">
        <lane id=":14_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.54" length="9.96" shape="281.52,396.06 279.05,395.53 277.03,396.11 275.46,397.80 274.33,400.60"/>
    </edge>
    <edge id=":14_1" function="internal">
        <lane id=":14_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.19" shape="281.52,396.06 277.93,394.92 274.17,394.29 270.35,394.13 266.57,394.39"/>
    </edge>
    <edge id=":14_2" function="internal">
        <lane id=":14_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="15.37" shape="281.52,396.06 277.98,394.16 275.24,391.64 273.28,388.50 272.12,384.74"/>
    </edge>
    <edge id=":14_3" function="internal">
        <lane id=":14_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="12.16" shape="275.27,384.15 276.19,387.12 277.73,389.60 279.91,391.59 282.72,393.09"/>
    </edge>
    <edge id=":14_4" function="internal">
        <lane id=":14_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="16.58" shape="275.27,384.15 275.69,388.11 275.63,392.41 275.15,396.68 274.33,400.60"/>
    </edge>
    <edge id=":14_5" function="internal">
        <lane id=":14_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.16" length="15.52" shape="275.27,384.15 275.35,388.15 273.93,391.19 271.01,393.27 266.57,394.39"/>
    </edge>
    <edge id=":14_6" function="internal">
        <lane id=":14_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.71" length="10.13" shape="266.18,391.21 269.17,390.48 271.16,389.16 272.15,387.25 272.12,384.74"/>
    </edge>
    <edge id=":14_7" function="internal">
        <lane id=":14_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="16.79" shape="266.18,391.21 270.20,390.98 274.57,391.22 278.88,391.92 282.72,393.09"/>
    </edge>
    <edge id=":14_8" function="internal">
        <lane id=":14_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.49" length="15.94" shape="266.18,391.21 270.83,391.29 273.74,392.88 274.90,395.98 274.33,400.60"/>
    </edge>
    <edge id=":14_9" function="internal">
        <lane id=":14_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="5.83" length="9.13" shape="271.24,399.76 271.57,397.12 270.90,395.34 269.23,394.43 266.57,394.39"/>
    </edge>
    <edge id=":14_10" function="internal">
        <lane id=":14_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.17" shape="271.24,399.76 272.05,396.07 272.51,392.29 272.56,388.48 272.12,384.74"/>
    </edge>
    <edge id=":14_11" function="internal">
        <lane id=":14_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.02" length="15.58" shape="271.24,399.76 272.99,395.52 275.48,393.00 278.73,392.19 282.72,393.09"/>
    </edge>
    <edge id=":15_0" function="internal">
        <lane id=":15_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="18.08" shape="252.20,522.85 247.75,522.64 243.53,521.51 239.55,519.45 235.80,516.48"/>
    </edge>
    <edge id=":15_1" function="internal">
        <lane id=":15_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.68" length="16.24" shape="252.20,522.85 247.72,522.41 244.96,520.51 243.93,517.15 244.63,512.33"/>
    </edge>
    <edge id=":15_2" function="internal">
        <lane id=":15_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.09" length="9.72" shape="247.71,513.19 247.26,516.15 247.83,518.21 249.42,519.37 252.03,519.65"/>
    </edge>
    <edge id=":15_3" function="internal">
        <lane id=":15_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.42" length="2.69" shape="247.71,513.19 246.64,515.66"/>
    </edge>
    <edge id=":15_6" function="internal">
        <lane id=":15_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.42" length="13.84" shape="246.64,515.66 245.75,517.71 243.12,519.77 239.80,519.36 235.80,516.48"/>
    </edge>
    <edge id=":15_4" function="internal">
        <lane id=":15_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="5.71" length="9.20" shape="238.00,514.16 240.23,515.76 242.07,515.99 243.54,514.84 244.63,512.33"/>
    </edge>
    <edge id=":15_5" function="internal">
        <lane id=":15_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.49" shape="238.00,514.16 241.22,516.72 244.64,518.49 248.24,519.47 252.03,519.65"/>
    </edge>
    <edge id=":16_0" function="internal">
        <lane id=":16_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.35" length="10.20" shape="367.40,41.49 366.80,38.63 365.70,36.34 364.10,34.63 361.99,33.50"/>
    </edge>
    <edge id=":16_1" function="internal">
        <lane id=":16_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.92" length="14.38" shape="367.40,41.49 367.53,37.53 368.91,34.62 371.55,32.76 375.43,31.96"/>
    </edge>
    <edge id=":16_2" function="internal">
        <lane id=":16_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.41" length="9.04" shape="375.63,35.15 373.19,35.66 371.53,36.83 370.66,38.65 370.58,41.15"/>
    </edge>
    <edge id=":16_3" function="internal">
        <lane id=":16_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="13.84" shape="375.63,35.15 372.05,35.26 368.70,35.07 365.41,34.51 361.99,33.50"/>
    </edge>
    <edge id=":16_4" function="internal">
        <lane id=":16_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="12.56" shape="363.06,30.49 366.28,31.47 369.14,31.97 372.06,32.09 375.43,31.96"/>
    </edge>
    <edge id=":16_5" function="internal">
        <lane id=":16_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.63" length="13.79" shape="363.06,30.49 366.01,32.03 368.24,34.33 369.77,37.36 370.58,41.15"/>
    </edge>
    <edge id=":17_0" function="internal">
        <lane id=":17_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.20" length="10.43" shape="379.91,151.41 379.06,148.56 377.62,146.57 375.57,145.45 372.92,145.20"/>
    </edge>
    <edge id=":17_1" function="internal">
        <lane id=":17_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.56" shape="379.91,151.41 377.76,136.01"/>
    </edge>
    <edge id=":17_2" function="internal">
        <lane id=":17_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.63" length="4.55" shape="379.91,151.41 379.81,147.07 379.90,146.88"/>
    </edge>
    <edge id=":17_12" function="internal">
        <lane id=":17_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.63" length="10.69" shape="379.90,146.88 381.19,144.10 384.05,142.48 388.39,142.24"/>
    </edge>
    <edge id=":17_3" function="internal">
        <lane id=":17_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.03" length="9.07" shape="388.11,145.43 385.53,145.57 383.83,146.53 383.01,148.30 383.07,150.89"/>
    </edge>
    <edge id=":17_4" function="internal">
        <lane id=":17_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.20" shape="388.11,145.43 384.34,145.17 380.52,145.03 376.70,145.04 372.92,145.20"/>
    </edge>
    <edge id=":17_5" function="internal">
        <lane id=":17_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.96" length="15.36" shape="388.11,145.43 383.94,144.53 380.82,142.67 378.76,139.82 377.76,136.01"/>
    </edge>
    <edge id=":17_6" function="internal">
        <lane id=":17_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.63" length="10.90" shape="380.94,135.66 381.65,138.32 383.13,140.30 385.38,141.61 388.39,142.24"/>
    </edge>
    <edge id=":17_7" function="internal">
        <lane id=":17_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.38" shape="380.94,135.66 383.07,150.89"/>
    </edge>
    <edge id=":17_8" function="internal">
        <lane id=":17_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.92" length="3.96" shape="380.94,135.66 380.81,139.62"/>
    </edge>
    <edge id=":17_13" function="internal">
        <lane id=":17_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.92" length="10.41" shape="380.81,139.62 379.43,142.53 376.80,144.39 372.92,145.20"/>
    </edge>
    <edge id=":17_9" function="internal">
        <lane id=":17_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.41" length="9.04" shape="372.72,142.01 375.16,141.50 376.81,140.33 377.68,138.50 377.76,136.01"/>
    </edge>
    <edge id=":17_10" function="internal">
        <lane id=":17_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.68" shape="372.72,142.01 376.57,141.85 380.55,141.84 384.54,141.98 388.39,142.24"/>
    </edge>
    <edge id=":17_11" function="internal">
        <lane id=":17_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.59" length="15.22" shape="372.72,142.01 376.66,142.35 379.69,143.95 381.83,146.79 383.07,150.89"/>
    </edge>
    <edge id=":18_0" function="internal">
        <lane id=":18_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.08" length="1.91" shape="401.50,261.30 401.58,261.86 401.61,262.25 401.56,262.64 401.43,263.19"/>
    </edge>
    <edge id=":18_1" function="internal">
        <lane id=":18_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="0.64" shape="398.32,262.46 398.36,262.27 398.38,262.14 398.37,262.01 398.34,261.83"/>
    </edge>
    <edge id=":19_0" function="internal">
        <lane id=":19_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.87" length="10.23" shape="375.17,402.41 372.44,402.65 370.45,403.75 369.18,405.72 368.64,408.54"/>
    </edge>
    <edge id=":19_1" function="internal">
        <lane id=":19_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="15.42" shape="375.17,402.41 371.35,402.31 367.46,402.47 363.59,402.88 359.82,403.50"/>
    </edge>
    <edge id=":19_2" function="internal">
        <lane id=":19_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.73" length="14.89" shape="375.17,402.41 371.07,401.56 368.46,399.61 367.34,396.55 367.71,392.38"/>
    </edge>
    <edge id=":19_3" function="internal">
        <lane id=":19_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.17" length="9.05" shape="370.82,393.11 370.60,395.65 371.28,397.51 372.87,398.70 375.36,399.21"/>
    </edge>
    <edge id=":19_4" function="internal">
        <lane id=":19_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.59" shape="370.82,393.11 370.03,396.88 369.40,400.78 368.93,404.71 368.64,408.54"/>
    </edge>
    <edge id=":19_5" function="internal">
        <lane id=":19_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.13" shape="370.82,393.11 369.38,396.99"/>
    </edge>
    <edge id=":19_12" function="internal">
        <lane id=":19_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.92" shape="369.38,396.99 367.06,400.01 363.88,402.18 359.82,403.50"/>
    </edge>
    <edge id=":19_6" function="internal">
        <lane id=":19_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="12.39" shape="359.20,400.37 362.34,399.35 364.80,397.67 366.59,395.35 367.71,392.38"/>
    </edge>
    <edge id=":19_7" function="internal">
        <lane id=":19_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="16.24" shape="359.20,400.37 363.09,399.73 367.24,399.31 371.42,399.13 375.36,399.21"/>
    </edge>
    <edge id=":19_8" function="internal">
        <lane id=":19_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.63" length="15.24" shape="359.20,400.37 363.53,400.13 366.55,401.41 368.25,404.21 368.64,408.54"/>
    </edge>
    <edge id=":19_9" function="internal">
        <lane id=":19_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.03" length="9.07" shape="365.45,408.37 365.22,405.79 364.20,404.13 362.40,403.36 359.82,403.50"/>
    </edge>
    <edge id=":19_10" function="internal">
        <lane id=":19_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="16.16" shape="365.45,408.37 365.75,404.45 366.25,400.33 366.91,396.23 367.71,392.38"/>
    </edge>
    <edge id=":19_11" function="internal">
        <lane id=":19_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.30" length="4.65" shape="365.45,408.37 366.26,404.15 366.45,403.86"/>
    </edge>
    <edge id=":19_13" function="internal">
        <lane id=":19_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.30" length="10.77" shape="366.45,403.86 368.18,401.22 371.22,399.57 375.36,399.21"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="18.82" shape="3.39,155.80 1.38,151.67 0.54,147.29 0.86,142.65 2.36,137.77"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.71" length="16.84" shape="3.39,155.80 1.52,151.59 1.91,148.23 4.57,145.73 9.50,144.07"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.11" length="10.10" shape="10.14,147.21 7.06,148.21 5.36,149.68 5.04,151.63 6.08,154.06"/>
    </edge>
    <edge id=":2_3" function="internal">
        <lane id=":2_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.38" length="17.33" shape="10.14,147.21 4.86,147.59 1.81,146.14 0.97,142.87 2.36,137.77"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="5.60" length="9.33" shape="5.32,138.99 4.57,141.74 5.02,143.50 6.66,144.28 9.50,144.07"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.71" shape="5.32,138.99 4.05,143.11 3.75,147.00 4.43,150.65 6.08,154.06"/>
    </edge>
    <edge id=":20_0" function="internal">
        <lane id=":20_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="14.02" shape="377.35,505.25 363.54,507.65"/>
    </edge>
    <edge id=":20_1" function="internal">
        <lane id=":20_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.94" length="14.32" shape="377.35,505.25 373.40,505.21 370.46,503.91 368.52,501.34 367.57,497.51"/>
    </edge>
    <edge id=":20_2" function="internal">
        <lane id=":20_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.44" length="9.03" shape="370.76,497.20 371.35,499.61 372.58,501.23 374.44,502.05 376.92,502.08"/>
    </edge>
    <edge id=":20_3" function="internal">
        <lane id=":20_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.34" length="14.14" shape="370.76,497.20 370.63,501.11 369.39,504.15 367.02,506.33 363.54,507.65"/>
    </edge>
    <edge id=":20_4" function="internal">
        <lane id=":20_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.91" length="9.40" shape="362.86,504.52 365.14,503.65 366.69,502.19 367.50,500.15 367.57,497.51"/>
    </edge>
    <edge id=":20_5" function="internal">
        <lane id=":20_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="14.28" shape="362.86,504.52 376.92,502.08"/>
    </edge>
    <edge id=":21_0" function="internal">
        <lane id=":21_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.11" length="9.88" shape="512.43,23.54 515.28,23.77 517.05,24.86 517.73,26.82 517.34,29.65"/>
    </edge>
    <edge id=":21_1" function="internal">
        <lane id=":21_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="3.92" length="3.29" shape="514.26,28.77 514.39,27.83 514.16,27.17 513.57,26.81 512.62,26.73"/>
    </edge>
    <edge id=":22_0" function="internal">
        <lane id=":22_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="10.55" shape="493.33,160.96 492.36,158.77 490.73,156.99 488.45,155.64 485.51,154.70"/>
    </edge>
    <edge id=":22_1" function="internal">
        <lane id=":22_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="14.04" shape="493.33,160.96 492.58,157.44 492.22,154.05 492.17,150.63 492.38,147.03"/>
    </edge>
    <edge id=":22_2" function="internal">
        <lane id=":22_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="12.95" shape="495.56,147.29 495.35,150.72 495.36,153.77 495.69,156.79 496.42,160.13"/>
    </edge>
    <edge id=":22_3" function="internal">
        <lane id=":22_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.78" length="3.98" shape="495.56,147.29 494.68,151.17"/>
    </edge>
    <edge id=":22_6" function="internal">
        <lane id=":22_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.78" length="10.76" shape="494.68,151.17 494.65,151.30 492.66,153.88 489.62,155.01 485.51,154.70"/>
    </edge>
    <edge id=":22_4" function="internal">
        <lane id=":22_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.23" length="9.05" shape="486.20,151.58 488.72,151.77 490.59,151.07 491.81,149.49 492.38,147.03"/>
    </edge>
    <edge id=":22_5" function="internal">
        <lane id=":22_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.05" shape="486.20,151.58 490.01,152.81 492.98,154.65 495.11,157.09 496.42,160.13"/>
    </edge>
    <edge id=":23_0" function="internal">
        <lane id=":23_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.92" length="2.33" shape="521.13,252.79 521.30,253.45 521.36,253.93 521.32,254.40 521.18,255.07"/>
    </edge>
    <edge id=":23_1" function="internal">
        <lane id=":23_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="0.78" shape="518.06,254.37 518.10,254.15 518.12,253.99 518.10,253.83 518.04,253.61"/>
    </edge>
    <edge id=":24_0" function="internal">
        <lane id=":24_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.54" shape="488.46,401.20 487.50,404.91 486.31,408.66 484.96,412.36 483.50,415.90"/>
    </edge>
    <edge id=":24_1" function="internal">
        <lane id=":24_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.78" length="15.17" shape="488.46,401.20 487.06,404.61 484.65,406.97 481.23,408.26 476.78,408.49"/>
    </edge>
    <edge id=":24_2" function="internal">
        <lane id=":24_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.43" length="10.60" shape="476.97,405.30 480.19,405.16 482.66,404.31 484.37,402.76 485.33,400.50"/>
    </edge>
    <edge id=":24_3" function="internal">
        <lane id=":24_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.52" length="15.73" shape="476.97,405.30 481.44,406.20 484.02,408.27 484.70,411.51 483.50,415.90"/>
    </edge>
    <edge id=":24_4" function="internal">
        <lane id=":24_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="5.89" length="9.11" shape="480.56,414.64 481.26,412.09 480.86,410.22 479.37,409.02 476.78,408.49"/>
    </edge>
    <edge id=":24_5" function="internal">
        <lane id=":24_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="14.94" shape="480.56,414.64 481.99,411.18 483.28,407.67 484.41,404.12 485.33,400.50"/>
    </edge>
    <edge id=":3_0" function="internal">
        <lane id=":3_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="10.86" shape="34.70,242.27 31.58,243.06 29.10,244.27 27.24,245.92 26.03,247.99"/>
    </edge>
    <edge id=":3_1" function="internal">
        <lane id=":3_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.70" length="14.98" shape="34.70,242.27 30.48,242.36 27.50,241.03 25.76,238.27 25.27,234.08"/>
    </edge>
    <edge id=":3_2" function="internal">
        <lane id=":3_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.13" length="9.06" shape="28.46,234.16 28.76,236.69 29.82,238.36 31.62,239.17 34.17,239.11"/>
    </edge>
    <edge id=":3_3" function="internal">
        <lane id=":3_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.12" shape="28.46,234.16 28.29,237.77 27.89,241.20 27.16,244.57 26.03,247.99"/>
    </edge>
    <edge id=":3_4" function="internal">
        <lane id=":3_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="13.01" shape="23.05,246.82 24.15,243.57 24.80,240.58 25.12,237.52 25.27,234.08"/>
    </edge>
    <edge id=":3_5" function="internal">
        <lane id=":3_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.16" shape="23.05,246.82 24.67,243.99 27.06,241.77 30.23,240.14 34.17,239.11"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="0.33" shape="18.27,376.06 18.17,375.74"/>
    </edge>
    <edge id=":4_1" function="internal">
        <lane id=":4_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="0.11" shape="21.25,374.89 21.28,374.99"/>
    </edge>
    <edge id=":6_0" function="internal">
        <lane id=":6_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.30" length="10.54" shape="175.11,40.08 172.72,40.34 170.57,41.38 168.67,43.22 167.02,45.85"/>
    </edge>
    <edge id=":6_1" function="internal">
        <lane id=":6_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.23" shape="175.11,40.08 171.50,39.75 168.06,39.19 164.66,38.41 161.16,37.43"/>
    </edge>
    <edge id=":6_2" function="internal">
        <lane id=":6_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="13.49" shape="162.08,34.37 165.46,35.32 168.61,36.06 171.80,36.58 175.30,36.89"/>
    </edge>
    <edge id=":6_3" function="internal">
        <lane id=":6_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.72" length="4.09" shape="162.08,34.37 165.79,36.09"/>
    </edge>
    <edge id=":6_6" function="internal">
        <lane id=":6_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.72" length="10.82" shape="165.79,36.09 165.89,36.13 167.98,38.63 168.36,41.87 167.02,45.85"/>
    </edge>
    <edge id=":6_4" function="internal">
        <lane id=":6_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.16" length="9.05" shape="164.16,44.40 164.98,41.99 164.75,40.02 163.47,38.50 161.16,37.43"/>
    </edge>
    <edge id=":6_5" function="internal">
        <lane id=":6_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.58" length="14.27" shape="164.16,44.40 166.36,40.96 168.95,38.56 171.93,37.21 175.30,36.89"/>
    </edge>
    <edge id=":7_0" function="internal">
        <lane id=":7_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.47" length="10.88" shape="146.82,125.14 143.95,125.43 141.73,126.56 140.14,128.53 139.21,131.35"/>
    </edge>
    <edge id=":7_1" function="internal">
        <lane id=":7_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.63" shape="146.82,125.14 131.20,125.03"/>
    </edge>
    <edge id=":7_2" function="internal">
        <lane id=":7_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.74" length="3.98" shape="146.82,125.14 142.92,124.41"/>
    </edge>
    <edge id=":7_12" function="internal">
        <lane id=":7_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.74" length="10.88" shape="142.92,124.41 142.73,124.37 140.08,122.47 138.89,119.44 139.16,115.27"/>
    </edge>
    <edge id=":7_3" function="internal">
        <lane id=":7_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.18" length="9.05" shape="142.29,115.93 142.13,118.47 142.85,120.32 144.46,121.48 146.96,121.95"/>
    </edge>
    <edge id=":7_4" function="internal">
        <lane id=":7_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.72" shape="142.29,115.93 139.21,131.35"/>
    </edge>
    <edge id=":7_5" function="internal">
        <lane id=":7_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.20" length="4.25" shape="142.29,115.93 140.90,119.82 140.82,119.91"/>
    </edge>
    <edge id=":7_13" function="internal">
        <lane id=":7_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.20" length="11.40" shape="140.82,119.91 138.59,122.63 135.35,124.37 131.20,125.03"/>
    </edge>
    <edge id=":7_6" function="internal">
        <lane id=":7_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.90" length="11.33" shape="131.11,121.84 134.13,121.35 136.48,120.10 138.15,118.07 139.16,115.27"/>
    </edge>
    <edge id=":7_7" function="internal">
        <lane id=":7_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.86" shape="131.11,121.84 146.96,121.95"/>
    </edge>
    <edge id=":7_8" function="internal">
        <lane id=":7_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.67" length="4.57" shape="131.11,121.84 135.35,122.33 135.60,122.48"/>
    </edge>
    <edge id=":7_14" function="internal">
        <lane id=":7_14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.67" length="10.52" shape="135.60,122.48 138.11,124.07 139.40,127.08 139.21,131.35"/>
    </edge>
    <edge id=":7_9" function="internal">
        <lane id=":7_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.09" length="9.06" shape="136.06,130.75 136.18,128.19 135.41,126.38 133.74,125.33 131.20,125.03"/>
    </edge>
    <edge id=":7_10" function="internal">
        <lane id=":7_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.78" shape="136.06,130.75 139.16,115.27"/>
    </edge>
    <edge id=":7_11" function="internal">
        <lane id=":7_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.82" length="4.49" shape="136.06,130.75 137.40,126.75 137.57,126.54"/>
    </edge>
    <edge id=":7_15" function="internal">
        <lane id=":7_15_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.82" length="11.03" shape="137.57,126.54 139.66,123.95 142.85,122.35 146.96,121.95"/>
    </edge>
    <edge id=":8_0" function="internal">
        <lane id=":8_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.48" length="12.63" shape="113.70,260.34 113.01,257.14 111.59,254.46 109.45,252.31 106.58,250.68"/>
    </edge>
    <edge id=":8_1" function="internal">
        <lane id=":8_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="16.21" shape="113.70,260.34 113.49,256.41 113.55,252.24 113.88,248.09 114.46,244.19"/>
    </edge>
    <edge id=":8_2" function="internal">
        <lane id=":8_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.69" length="15.00" shape="113.70,260.34 113.90,256.11 115.45,253.23 118.33,251.70 122.56,251.53"/>
    </edge>
    <edge id=":8_3" function="internal">
        <lane id=":8_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.12" length="9.06" shape="122.24,254.71 119.68,254.82 117.94,255.74 117.01,257.48 116.89,260.03"/>
    </edge>
    <edge id=":8_4" function="internal">
        <lane id=":8_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="16.22" shape="122.24,254.71 118.34,254.14 114.27,253.24 110.27,252.06 106.58,250.68"/>
    </edge>
    <edge id=":8_5" function="internal">
        <lane id=":8_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.78" length="14.22" shape="122.24,254.71 119.08,253.48 116.41,250.89 114.72,247.58 114.46,244.19"/>
    </edge>
    <edge id=":8_6" function="internal">
        <lane id=":8_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.54" length="9.74" shape="117.60,244.79 117.47,247.50 118.26,249.53 119.96,250.87 122.56,251.53"/>
    </edge>
    <edge id=":8_7" function="internal">
        <lane id=":8_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.30" shape="117.60,244.79 117.03,248.55 116.71,252.39 116.67,256.24 116.89,260.03"/>
    </edge>
    <edge id=":8_8" function="internal">
        <lane id=":8_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.67" length="15.07" shape="117.60,244.79 116.21,248.82 113.91,251.15 110.70,251.77 106.58,250.68"/>
    </edge>
    <edge id=":8_9" function="internal">
        <lane id=":8_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.10" length="9.06" shape="107.83,247.74 110.31,248.39 112.24,248.02 113.62,246.62 114.46,244.19"/>
    </edge>
    <edge id=":8_10" function="internal">
        <lane id=":8_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.27" shape="107.83,247.74 111.37,249.08 115.06,250.17 118.81,250.99 122.56,251.53"/>
    </edge>
    <edge id=":8_11" function="internal">
        <lane id=":8_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="10.55" length="15.77" shape="107.83,247.74 110.92,249.77 113.74,252.88 115.87,256.49 116.89,260.03"/>
    </edge>
    <edge id=":9_0" function="internal">
        <lane id=":9_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.08" length="7.42" shape="131.29,395.50 129.28,395.29 127.79,394.50 126.80,393.12 126.33,391.16"/>
    </edge>
    <edge id=":9_1" function="internal">
        <lane id=":9_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="3.91" length="2.47" shape="129.52,390.85 129.67,391.51 130.00,391.97 130.50,392.23 131.17,392.30"/>
    </edge>

    <edge id="-1000" from="6" to="1" priority="11" type="highway.secondary" shape="169.12,38.14 159.01,35.12 148.90,32.29 138.78,29.82 128.64,27.86 118.48,26.51 108.31,25.86 98.11,25.93 87.90,26.68 77.66,28.06 67.41,29.94 57.16,32.18 46.89,34.60">
        <lane id="-1000_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="114.17" shape="161.16,37.43 158.57,36.66 148.50,33.84 138.44,31.39 128.38,29.44 118.33,28.11 108.26,27.46 98.18,27.52 88.06,28.27 77.92,29.64 67.73,31.51 57.51,33.74 48.85,35.78"/>
    </edge>
    <edge id="-1001" from="2" to="1" priority="10" type="highway.tertiary">
        <lane id="-1001_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="110.72" shape="2.36,137.77 44.79,35.50"/>
    </edge>
    <edge id="-1002" from="7" to="2" priority="11" type="highway.secondary" shape="139.13,123.21 117.42,123.82 0.00,147.63">
        <lane id="-1002_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="123.25" shape="131.20,125.03 117.61,125.42 10.14,147.21"/>
    </edge>
    <edge id="-1003" from="3" to="2" priority="3" type="highway.residential" shape="26.67,242.00 26.95,230.60 26.85,219.31 26.00,208.23 24.17,197.43 21.21,186.95 17.12,176.78 12.03,166.89 6.21,157.21 0.00,147.63">
        <lane id="-1003_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="82.90" shape="25.27,234.08 25.35,230.59 25.25,219.38 24.41,208.43 22.61,197.78 19.69,187.46 15.66,177.44 10.63,167.67 4.85,158.05 3.39,155.80"/>
    </edge>
    <edge id="-1004" from="8" to="3" priority="3" type="highway.residential" shape="114.54,252.32 103.93,247.82 93.27,243.82 82.50,240.72 71.59,238.79 60.53,238.14 49.33,238.66 38.03,240.08 26.67,242.00">
        <lane id="-1004_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="73.64" shape="106.58,250.68 103.34,249.31 92.76,245.34 82.14,242.28 71.40,240.38 60.52,239.74 49.47,240.25 38.26,241.67 34.70,242.27"/>
    </edge>
    <edge id="-1005" from="4" to="3" priority="3" type="highway.residential" shape="19.74,375.42 16.84,364.98 14.14,354.55 11.82,344.14 10.06,333.75 8.99,323.41 8.69,313.10 9.23,302.84 10.59,292.62 12.73,282.44 15.55,272.29 18.93,262.18 22.70,252.08 26.67,242.00">
        <lane id="-1005_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="132.43" shape="18.17,375.74 15.29,365.39 12.58,354.92 10.25,344.44 8.48,333.97 7.39,323.51 7.09,313.08 7.63,302.69 9.01,292.35 11.17,282.06 14.02,271.82 17.42,261.64 21.21,251.51 23.05,246.82"/>
    </edge>
    <edge id="-1007" from="10" to="4" priority="3" type="highway.residential" shape="134.79,481.40 124.28,483.89 113.77,486.23 103.24,488.30 92.70,489.96 82.15,491.14 71.57,491.78 60.98,491.86 50.37,491.39 39.74,490.44 29.09,489.08 18.44,487.45 7.79,485.67 13.69,476.17 19.21,466.62 23.97,457.00 27.69,447.26 30.15,437.38 31.23,427.36 30.95,417.19 29.40,406.88 26.81,396.46 23.47,385.96 19.74,375.42">
        <lane id="-1007_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="249.13" shape="134.87,483.02 124.64,485.45 114.09,487.80 103.52,489.87 92.91,491.55 82.28,492.74 71.62,493.38 60.95,493.46 50.26,492.99 39.56,492.03 28.87,490.67 18.19,489.03 5.17,486.86 12.32,475.35 17.79,465.87 22.50,456.36 26.16,446.78 28.57,437.10 29.63,427.30 29.35,417.33 27.83,407.20 25.27,396.90 21.95,386.47 18.27,376.06"/>
    </edge>
    <edge id="-1008" from="11" to="6" priority="11" type="highway.secondary" shape="256.99,0.00 249.38,9.16 241.50,17.72 233.14,25.17 224.13,31.11 214.36,35.35 203.85,37.88 192.69,38.91 181.03,38.82 169.12,38.14">
        <lane id="-1008_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="86.50" shape="251.38,9.25 250.58,10.21 242.63,18.86 234.12,26.44 224.89,32.52 214.87,36.87 204.12,39.46 192.75,40.51 180.98,40.42 175.11,40.08"/>
    </edge>
    <edge id="-1009" from="7" to="6" priority="11" type="highway.secondary" shape="139.13,123.21 144.63,97.03 156.00,87.32 155.85,64.41 169.12,38.14">
        <lane id="-1009_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="78.82" shape="139.16,115.27 143.17,96.17 154.39,86.58 154.25,64.03 164.16,44.40"/>
    </edge>
    <edge id="-1010" from="12" to="7" priority="3" type="highway.residential" shape="286.59,147.69 276.27,144.66 265.94,141.69 255.59,138.84 245.21,136.18 234.80,133.74 224.33,131.57 213.82,129.67 203.27,128.07 192.66,126.75 182.01,125.69 171.33,124.85 160.61,124.20 149.87,123.67 139.13,123.21">
        <lane id="-1010_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="132.59" shape="277.22,146.60 275.83,146.19 265.51,143.23 255.18,140.39 244.83,137.73 234.45,135.31 224.03,133.14 213.56,131.25 203.05,129.66 192.48,128.34 181.87,127.28 171.22,126.45 160.52,125.80 149.80,125.27 146.82,125.14"/>
    </edge>
    <edge id="-1011" from="8" to="7" priority="10" type="highway.tertiary">
        <lane id="-1011_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="115.48" shape="114.46,244.19 136.06,130.75"/>
    </edge>
    <edge id="-1012" from="13" to="8" priority="11" type="highway.secondary" shape="277.76,273.53 193.32,260.34 114.54,252.32">
        <lane id="-1012_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="149.18" shape="270.12,273.95 193.12,261.93 122.24,254.71"/>
    </edge>
    <edge id="-1013" from="9" to="8" priority="10" type="highway.tertiary">
        <lane id="-1013_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="131.43" shape="126.33,391.16 113.70,260.34"/>
    </edge>
    <edge id="-1014" from="14" to="9" priority="11" type="highway.secondary" shape="275.06,391.73 240.19,396.03 200.26,390.99 183.93,391.87 128.21,394.01">
        <lane id="-1014_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="135.86" shape="266.57,394.39 240.19,397.65 200.21,392.59 184.01,393.47 131.29,395.50"/>
    </edge>
    <edge id="-1015" from="15" to="10" priority="3" type="highway.residential" shape="243.66,521.71 235.33,513.83 226.88,506.30 218.18,499.42 209.14,493.45 199.69,488.59 189.79,484.92 179.45,482.46 168.69,481.09 157.60,480.64 146.26,480.85 134.79,481.40">
        <lane id="-1015_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="110.40" shape="235.80,516.48 234.25,515.01 225.85,507.53 217.24,500.72 208.33,494.84 199.04,490.06 189.33,486.46 179.16,484.04 168.56,482.69 157.58,482.24 146.31,482.45 135.17,482.98"/>
    </edge>
    <edge id="-1016" from="16" to="11" priority="3" type="highway.residential" shape="368.19,34.01 358.22,30.46 348.24,26.96 338.23,23.52 328.20,20.18 318.13,16.96 308.02,13.87 297.87,10.91 287.69,8.06 277.47,5.32 267.24,2.64 256.99,0.00">
        <lane id="-1016_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="101.09" shape="361.99,33.50 357.68,31.97 347.71,28.47 337.72,25.04 327.70,21.70 317.65,18.49 307.56,15.40 297.43,12.45 287.27,9.61 277.06,6.86 266.84,4.19 265.40,3.82"/>
    </edge>
    <edge id="-1017" from="12" to="11" priority="3" type="highway.residential">
        <lane id="-1017_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="130.64" shape="283.20,138.89 257.52,10.80"/>
    </edge>
    <edge id="-1018" from="17" to="12" priority="10" type="highway.tertiary" shape="380.15,143.14 315.62,147.27 306.01,149.08 286.59,147.69">
        <lane id="-1018_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="79.58" shape="372.92,145.20 315.82,148.86 306.10,150.69 293.66,149.80"/>
    </edge>
    <edge id="-1019" from="13" to="12" priority="3" type="highway.residential">
        <lane id="-1019_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="111.46" shape="276.69,265.95 284.49,154.77"/>
    </edge>
    <edge id="-1020" from="14" to="13" priority="3" type="highway.residential" shape="275.06,391.73 273.03,380.93 271.19,370.14 269.70,359.35 268.70,348.58 268.30,337.82 268.54,327.07 269.43,316.34 270.92,305.62 272.90,294.92 275.24,284.22 277.76,273.53">
        <lane id="-1020_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="105.38" shape="272.12,384.74 271.46,381.21 269.61,370.38 268.11,359.53 267.10,348.68 266.69,337.83 266.94,326.99 267.84,316.16 269.34,305.37 271.33,294.60 273.68,283.87 274.49,280.41"/>
    </edge>
    <edge id="-1021" from="19" to="14" priority="3" type="highway.residential" shape="367.48,400.34 356.92,402.45 346.40,404.20 335.94,405.24 325.58,405.35 315.31,404.40 305.14,402.37 295.06,399.41 285.04,395.75 275.06,391.73">
        <lane id="-1021_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="80.11" shape="359.82,403.50 357.21,404.03 346.61,405.78 336.03,406.84 325.51,406.95 315.08,405.98 304.76,403.93 294.56,400.93 284.47,397.25 281.52,396.06"/>
    </edge>
    <edge id="-1022" from="15" to="14" priority="10" type="highway.tertiary" shape="243.66,521.71 260.84,460.49 258.34,452.03 260.56,445.45 275.06,391.73">
        <lane id="-1022_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="116.93" shape="244.63,512.33 259.17,460.51 256.67,452.00 259.03,444.99 271.24,399.76"/>
    </edge>
    <edge id="-1023" from="20" to="15" priority="10" type="highway.tertiary" shape="369.89,504.63 359.49,506.89 349.07,509.10 338.65,511.20 328.20,513.14 317.72,514.89 307.22,516.43 296.68,517.74 286.12,518.84 275.53,519.74 264.92,520.49 254.29,521.13 243.66,521.71">
        <lane id="-1023_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="112.53" shape="363.54,507.65 359.82,508.46 349.40,510.67 338.95,512.77 328.48,514.72 317.97,516.47 307.43,518.01 296.87,519.33 286.27,520.43 275.65,521.34 265.02,522.09 254.38,522.73 252.20,522.85"/>
    </edge>
    <edge id="-1024" from="21" to="16" priority="11" type="highway.secondary">
        <lane id="-1024_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="137.26" shape="512.62,26.73 375.63,35.15"/>
    </edge>
    <edge id="-1025" from="17" to="16" priority="11" type="highway.secondary">
        <lane id="-1025_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="95.08" shape="377.76,136.01 367.40,41.49"/>
    </edge>
    <edge id="-1026" from="22" to="17" priority="3" type="highway.residential" shape="493.34,154.80 466.73,148.89 421.63,146.71 380.15,143.14">
        <lane id="-1026_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="98.04" shape="485.51,154.70 466.52,150.48 421.52,148.30 388.11,145.43"/>
    </edge>
    <edge id="-1027" from="18" to="17" priority="10" type="highway.tertiary">
        <lane id="-1027_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="111.94" shape="398.34,261.83 379.91,151.41"/>
    </edge>
    <edge id="-1028" from="19" to="18" priority="3" type="highway.residential">
        <lane id="-1028_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="133.48" shape="367.71,392.38 398.32,262.46"/>
    </edge>
    <edge id="-1029" from="24" to="19" priority="3" type="highway.residential">
        <lane id="-1029_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="101.80" shape="476.78,408.49 375.17,402.41"/>
    </edge>
    <edge id="-1030" from="20" to="19" priority="10" type="highway.tertiary" shape="369.89,504.63 368.85,494.22 367.89,483.81 367.08,473.39 366.47,462.97 366.10,452.54 365.99,442.11 366.11,431.67 366.44,421.23 366.92,410.79 367.48,400.34">
        <lane id="-1030_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="89.28" shape="367.57,497.51 367.26,494.37 366.30,483.94 365.48,473.50 364.87,463.04 364.50,452.58 364.39,442.11 364.51,431.64 364.84,421.17 365.32,410.71 365.45,408.37"/>
    </edge>
    <edge id="-1032" from="22" to="21" priority="10" type="highway.tertiary" shape="493.34,154.80 494.18,144.63 495.07,134.46 496.07,124.32 497.23,114.20 498.59,104.12 500.17,94.08 502.00,84.09 504.06,74.13 506.35,64.22 508.83,54.35 511.48,44.50 514.23,34.68 517.05,24.86">
        <lane id="-1032_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="120.53" shape="492.38,147.03 492.58,144.49 493.47,134.32 494.48,124.15 495.64,114.00 497.01,103.89 498.60,93.82 500.43,83.78 502.50,73.79 504.79,63.85 507.28,53.94 509.93,44.08 512.69,34.24 514.26,28.77"/>
    </edge>
    <edge id="-1033" from="23" to="22" priority="3" type="highway.residential">
        <lane id="-1033_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="95.89" shape="518.04,253.61 493.33,160.96"/>
    </edge>
    <edge id="-1034" from="24" to="23" priority="11" type="highway.secondary">
        <lane id="-1034_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="149.74" shape="485.33,400.50 518.06,254.37"/>
    </edge>
    <edge id="1000" from="1" to="6" priority="11" type="highway.secondary" shape="46.89,34.60 57.16,32.18 67.41,29.94 77.66,28.06 87.90,26.68 98.11,25.93 108.31,25.86 118.48,26.51 128.64,27.86 138.78,29.82 148.90,32.29 159.01,35.12 169.12,38.14">
        <lane id="1000_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="115.84" shape="48.12,32.67 56.80,30.62 67.10,28.37 77.41,26.48 87.73,25.09 98.05,24.33 108.36,24.26 118.64,24.92 128.90,26.28 139.12,28.26 149.31,30.75 159.46,33.59 162.08,34.37"/>
    </edge>
    <edge id="1001" from="1" to="2" priority="10" type="highway.tertiary">
        <lane id="1001_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="110.72" shape="47.74,36.73 5.32,138.99"/>
    </edge>
    <edge id="1002" from="2" to="7" priority="11" type="highway.secondary" shape="0.00,147.63 117.42,123.82 139.13,123.21">
        <lane id="1002_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="123.80" shape="9.50,144.07 117.24,122.23 131.11,121.84"/>
    </edge>
    <edge id="1003" from="2" to="3" priority="3" type="highway.residential" shape="0.00,147.63 6.21,157.21 12.03,166.89 17.12,176.78 21.21,186.95 24.17,197.43 26.00,208.23 26.85,219.31 26.95,230.60 26.67,242.00">
        <lane id="1003_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="84.82" shape="6.08,154.06 7.57,156.36 13.43,166.11 18.57,176.11 22.72,186.43 25.73,197.08 27.59,208.04 28.45,219.24 28.55,230.61 28.46,234.16"/>
    </edge>
    <edge id="1004" from="3" to="8" priority="3" type="highway.residential" shape="26.67,242.00 38.03,240.08 49.33,238.66 60.53,238.14 71.59,238.79 82.50,240.72 93.27,243.82 103.93,247.82 114.54,252.32">
        <lane id="1004_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="75.46" shape="34.17,239.11 37.80,238.50 49.20,237.06 60.54,236.53 71.78,237.20 82.86,239.16 93.77,242.30 104.53,246.34 107.83,247.74"/>
    </edge>
    <edge id="1005" from="3" to="4" priority="3" type="highway.residential" shape="26.67,242.00 22.70,252.08 18.93,262.18 15.55,272.29 12.73,282.44 10.59,292.62 9.23,302.84 8.69,313.10 8.99,323.41 10.06,333.75 11.82,344.14 14.14,354.55 16.84,364.98 19.74,375.42">
        <lane id="1005_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="130.37" shape="26.03,247.99 24.19,252.65 20.44,262.71 17.08,272.76 14.28,282.82 12.17,292.89 10.82,302.99 10.30,313.12 10.59,323.30 11.65,333.54 13.39,343.83 15.69,354.17 18.38,364.56 21.25,374.89"/>
    </edge>
    <edge id="1006" from="4" to="10" priority="3" type="highway.residential" shape="19.74,375.42 23.47,385.96 26.81,396.46 29.40,406.88 30.95,417.19 31.23,427.36 30.15,437.38 27.69,447.26 23.97,457.00 19.21,466.62 13.69,476.17 7.79,485.67 18.44,487.45 29.09,489.08 39.74,490.44 50.37,491.39 60.98,491.86 71.57,491.78 82.15,491.14 92.70,489.96 103.24,488.30 113.77,486.23 124.28,483.89 134.79,481.40">
        <lane id="1006_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="241.17" shape="21.28,374.99 24.99,385.45 28.35,396.03 30.97,406.57 32.55,417.05 32.84,427.42 31.73,437.66 29.22,447.74 25.44,457.64 20.62,467.38 15.06,476.99 10.41,484.49 18.70,485.87 29.32,487.50 39.91,488.84 50.47,489.79 61.01,490.26 71.52,490.18 82.01,489.55 92.49,488.38 102.96,486.72 113.44,484.67 123.92,482.33 134.13,479.91"/>
    </edge>
    <edge id="1008" from="6" to="11" priority="11" type="highway.secondary" shape="169.12,38.14 181.03,38.82 192.69,38.91 203.85,37.88 214.36,35.35 224.13,31.11 233.14,25.17 241.50,17.72 249.38,9.16 256.99,0.00">
        <lane id="1008_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="83.50" shape="175.30,36.89 181.08,37.22 192.62,37.31 203.59,36.30 213.85,33.83 223.36,29.70 232.17,23.89 240.38,16.58 248.17,8.10 248.92,7.20"/>
    </edge>
    <edge id="1009" from="6" to="7" priority="11" type="highway.secondary" shape="169.12,38.14 155.85,64.41 156.00,87.32 144.63,97.03 139.13,123.21">
        <lane id="1009_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="78.07" shape="167.02,45.85 157.46,64.79 157.60,88.05 146.08,97.89 142.29,115.93"/>
    </edge>
    <edge id="1010" from="7" to="12" priority="3" type="highway.residential" shape="139.13,123.21 149.87,123.67 160.61,124.20 171.33,124.85 182.01,125.69 192.66,126.75 203.27,128.07 213.82,129.67 224.33,131.57 234.80,133.74 245.21,136.18 255.59,138.84 265.94,141.69 276.27,144.66 286.59,147.69">
        <lane id="1010_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="133.37" shape="146.96,121.95 149.95,122.08 160.70,122.60 171.44,123.26 182.16,124.09 192.84,125.16 203.49,126.49 214.09,128.09 224.64,130.00 235.14,132.18 245.59,134.63 256.00,137.30 266.38,140.15 276.72,143.12 278.13,143.53"/>
    </edge>
    <edge id="1011" from="7" to="8" priority="10" type="highway.tertiary">
        <lane id="1011_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="115.48" shape="139.21,131.35 117.60,244.79"/>
    </edge>
    <edge id="1012" from="8" to="13" priority="11" type="highway.secondary" shape="114.54,252.32 193.32,260.34 277.76,273.53">
        <lane id="1012_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="149.35" shape="122.56,251.53 193.53,258.75 270.61,270.79"/>
    </edge>
    <edge id="1013" from="8" to="9" priority="10" type="highway.tertiary">
        <lane id="1013_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="131.43" shape="116.89,260.03 129.52,390.85"/>
    </edge>
    <edge id="1014" from="9" to="14" priority="11" type="highway.secondary" shape="128.21,394.01 183.93,391.87 200.26,390.99 240.19,396.03 275.06,391.73">
        <lane id="1014_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="135.58" shape="131.17,392.30 183.86,390.28 200.32,389.38 240.19,394.42 266.18,391.21"/>
    </edge>
    <edge id="1015" from="10" to="15" priority="3" type="highway.residential" shape="134.79,481.40 146.26,480.85 157.60,480.64 168.69,481.09 179.45,482.46 189.79,484.92 199.69,488.59 209.14,493.45 218.18,499.42 226.88,506.30 235.33,513.83 243.66,521.71">
        <lane id="1015_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="112.98" shape="135.01,479.78 146.21,479.25 157.62,479.04 168.83,479.50 179.73,480.88 190.26,483.39 200.33,487.12 209.95,492.07 219.12,498.12 227.90,505.07 236.41,512.66 238.00,514.16"/>
    </edge>
    <edge id="1016" from="11" to="16" priority="3" type="highway.residential" shape="256.99,0.00 267.24,2.64 277.47,5.32 287.69,8.06 297.87,10.91 308.02,13.87 318.13,16.96 328.20,20.18 338.23,23.52 348.24,26.96 358.22,30.46 368.19,34.01">
        <lane id="1016_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="101.38" shape="266.20,0.72 267.64,1.09 277.89,3.77 288.11,6.52 298.31,9.37 308.48,12.34 318.61,15.44 328.70,18.66 338.75,22.00 348.76,25.44 358.75,28.95 363.06,30.49"/>
    </edge>
    <edge id="1017" from="11" to="12" priority="3" type="highway.residential">
        <lane id="1017_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="130.64" shape="260.66,10.17 286.33,138.26"/>
    </edge>
    <edge id="1018" from="12" to="17" priority="10" type="highway.tertiary" shape="286.59,147.69 306.01,149.08 315.62,147.27 380.15,143.14">
        <lane id="1018_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="79.14" shape="293.89,146.61 305.92,147.47 315.42,145.68 372.72,142.01"/>
    </edge>
    <edge id="1019" from="12" to="13" priority="3" type="highway.residential">
        <lane id="1019_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="111.46" shape="287.68,154.99 279.88,266.17"/>
    </edge>
    <edge id="1020" from="13" to="14" priority="3" type="highway.residential" shape="277.76,273.53 275.24,284.22 272.90,294.92 270.92,305.62 269.43,316.34 268.54,327.07 268.30,337.82 268.70,348.58 269.70,359.35 271.19,370.14 273.03,380.93 275.06,391.73">
        <lane id="1020_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="104.04" shape="277.61,281.15 276.80,284.57 274.47,295.23 272.50,305.88 271.02,316.52 270.14,327.16 269.90,337.80 270.30,348.47 271.29,359.17 272.77,369.89 274.61,380.65 275.27,384.15"/>
    </edge>
    <edge id="1021" from="14" to="19" priority="3" type="highway.residential" shape="275.06,391.73 285.04,395.75 295.06,399.41 305.14,402.37 315.31,404.40 325.58,405.35 335.94,405.24 346.40,404.20 356.92,402.45 367.48,400.34">
        <lane id="1021_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="78.25" shape="282.72,393.09 285.62,394.26 295.56,397.89 305.52,400.82 315.54,402.81 325.64,403.75 335.86,403.64 346.19,402.61 356.63,400.88 359.20,400.37"/>
    </edge>
    <edge id="1022" from="14" to="15" priority="10" type="highway.tertiary" shape="275.06,391.73 260.56,445.45 258.34,452.03 260.84,460.49 243.66,521.71">
        <lane id="1022_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="116.95" shape="274.33,400.60 262.09,445.92 260.02,452.06 262.50,460.48 247.71,513.19"/>
    </edge>
    <edge id="1023" from="15" to="20" priority="10" type="highway.tertiary" shape="243.66,521.71 254.29,521.13 264.92,520.49 275.53,519.74 286.12,518.84 296.68,517.74 307.22,516.43 317.72,514.89 328.20,513.14 338.65,511.20 349.07,509.10 359.49,506.89 369.89,504.63">
        <lane id="1023_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="112.02" shape="252.03,519.65 254.20,519.53 264.81,518.89 275.40,518.15 285.97,517.24 296.50,516.15 307.00,514.84 317.48,513.31 327.92,511.57 338.34,509.63 348.75,507.54 359.15,505.33 362.86,504.52"/>
    </edge>
    <edge id="1024" from="16" to="21" priority="11" type="highway.secondary">
        <lane id="1024_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="137.26" shape="375.43,31.96 512.43,23.54"/>
    </edge>
    <edge id="1025" from="16" to="17" priority="11" type="highway.secondary">
        <lane id="1025_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="95.08" shape="370.58,41.15 380.94,135.66"/>
    </edge>
    <edge id="1026" from="17" to="22" priority="3" type="highway.residential" shape="380.15,143.14 421.63,146.71 466.73,148.89 493.34,154.80">
        <lane id="1026_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="98.46" shape="388.39,142.24 421.74,145.11 466.95,147.29 486.20,151.58"/>
    </edge>
    <edge id="1027" from="17" to="18" priority="10" type="highway.tertiary">
        <lane id="1027_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="111.94" shape="383.07,150.89 401.50,261.30"/>
    </edge>
    <edge id="1028" from="18" to="19" priority="3" type="highway.residential">
        <lane id="1028_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="133.48" shape="401.43,263.19 370.82,393.11"/>
    </edge>
    <edge id="1029" from="19" to="24" priority="3" type="highway.residential">
        <lane id="1029_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="101.80" shape="375.36,399.21 476.97,405.30"/>
    </edge>
    <edge id="1030" from="19" to="20" priority="10" type="highway.tertiary" shape="367.48,400.34 366.92,410.79 366.44,421.23 366.11,431.67 365.99,442.11 366.10,452.54 366.47,462.97 367.08,473.39 367.89,483.81 368.85,494.22 369.89,504.63">
        <lane id="1030_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="88.80" shape="368.64,408.54 368.52,410.87 368.04,421.29 367.71,431.71 367.59,442.11 367.70,452.51 368.07,462.89 368.67,473.28 369.49,483.67 370.45,494.06 370.76,497.20"/>
    </edge>
    <edge id="1031" from="20" to="24" priority="3" type="highway.residential" shape="369.89,504.63 380.11,503.26 390.33,502.00 400.55,500.93 410.77,500.12 420.98,499.64 431.19,499.54 441.40,499.81 451.61,500.45 461.81,501.41 472.01,502.65 482.21,504.08 492.41,505.60 485.97,495.09 480.22,484.53 475.75,473.88 473.01,463.11 472.23,452.20 473.42,441.15 476.34,429.98 480.54,418.72 485.43,407.41">
        <lane id="1031_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="207.34" shape="376.92,502.08 379.91,501.68 390.15,500.41 400.40,499.33 410.67,498.52 420.94,498.04 431.21,497.94 441.47,498.21 451.73,498.85 461.98,499.82 472.22,501.06 482.44,502.49 489.25,503.51 484.59,495.89 478.77,485.22 474.23,474.39 471.42,463.36 470.62,452.17 471.84,440.86 474.81,429.49 479.06,418.12 480.56,414.64"/>
    </edge>
    <edge id="1032" from="21" to="22" priority="10" type="highway.tertiary" shape="517.05,24.86 514.23,34.68 511.48,44.50 508.83,54.35 506.35,64.22 504.06,74.13 502.00,84.09 500.17,94.08 498.59,104.12 497.23,114.20 496.07,124.32 495.07,134.46 494.18,144.63 493.34,154.80">
        <lane id="1032_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="119.90" shape="517.34,29.65 515.77,35.11 513.02,44.92 510.38,54.75 507.90,64.60 505.62,74.48 503.57,84.39 501.75,94.35 500.17,104.35 498.82,114.40 497.66,124.49 496.66,134.61 495.77,144.76 495.56,147.29"/>
    </edge>
    <edge id="1033" from="22" to="23" priority="3" type="highway.residential">
        <lane id="1033_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="95.89" shape="496.42,160.13 521.13,252.79"/>
    </edge>
    <edge id="1034" from="23" to="24" priority="11" type="highway.secondary">
        <lane id="1034_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="149.74" shape="521.18,255.07 488.46,401.20"/>
    </edge>
    <edge id="1035" from="24" to="20" priority="3" type="highway.residential" shape="485.43,407.41 480.54,418.72 476.34,429.98 473.42,441.15 472.23,452.20 473.01,463.11 475.75,473.88 480.22,484.53 485.97,495.09 492.41,505.60 482.21,504.08 472.01,502.65 461.81,501.41 451.61,500.45 441.40,499.81 431.19,499.54 420.98,499.64 410.77,500.12 400.55,500.93 390.33,502.00 380.11,503.26 369.89,504.63">
        <lane id="1035_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="217.09" shape="483.50,415.90 482.03,419.32 477.87,430.46 475.00,441.44 473.84,452.23 474.59,462.85 477.27,473.37 481.66,483.84 487.36,494.29 495.56,507.69 481.98,505.66 471.80,504.24 461.64,503.00 451.48,502.04 441.33,501.41 431.18,501.14 421.03,501.24 410.87,501.72 400.70,502.52 390.51,503.59 380.32,504.85 377.35,505.25"/>
    </edge>

    <tlLogic id="1" type="static" programID="0" offset="0">
        <phase duration="42" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="42" state="GG"/>
        <phase duration="3"  state="yy"/>
    </tlLogic>
    <tlLogic id="10" type="static" programID="0" offset="0">
        <phase duration="82" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="5"  state="rr"/>
    </tlLogic>
    <tlLogic id="12" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="22" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrr"/>
        <phase duration="3"  state="yyyyrr"/>
        <phase duration="42" state="GrrrGG"/>
        <phase duration="3"  state="yrrryy"/>
    </tlLogic>
    <tlLogic id="4" type="static" programID="0" offset="0">
        <phase duration="82" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="5"  state="rr"/>
    </tlLogic>
    <tlLogic id="7" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>

    <junction id="1" type="traffic_light" x="46.89" y="34.60" incLanes="-1000_0 -1001_0" intLanes=":1_0_0 :1_1_0" shape="49.22,37.34 47.75,31.11 45.84,31.87 45.05,32.43 44.36,33.12 43.78,33.94 43.31,34.89">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="10" type="traffic_light" x="134.79" y="481.40" incLanes="-1015_0 1006_0" intLanes=":10_0_0 :10_1_0" shape="135.24,484.58 134.94,478.18 134.50,478.21 134.35,478.23 134.19,478.25 134.01,478.29 133.77,478.35">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="11" type="priority" x="256.99" y="0.00" incLanes="-1017_0 -1016_0 1008_0" intLanes=":11_0_0 :11_1_0 :11_2_0 :11_3_0 :11_4_0 :11_5_0" shape="255.96,11.12 262.23,9.86 262.05,6.92 262.37,5.99 262.97,5.42 263.85,5.22 265.00,5.37 266.60,-0.83 263.08,-1.41 259.71,-1.28 256.49,-0.46 253.41,1.05 250.48,3.27 247.69,6.18 252.61,10.27 254.12,9.00 254.73,8.94 255.23,9.28 255.64,10.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="12" type="traffic_light" x="286.59" y="147.69" incLanes="-1018_0 1017_0 1010_0 -1019_0" intLanes=":12_0_0 :12_1_0 :12_12_0 :12_3_0 :12_4_0 :12_13_0 :12_6_0 :12_7_0 :12_14_0 :12_9_0 :12_10_0 :12_15_0" shape="293.55,151.40 294.01,145.01 291.22,144.08 290.10,143.08 289.18,141.72 288.45,140.01 287.90,137.95 281.63,139.21 281.64,141.26 281.26,141.87 280.62,142.19 279.73,142.24 278.58,142.00 276.77,148.14 278.73,148.85 280.32,149.71 281.53,150.72 282.36,151.88 282.82,153.19 282.90,154.65 289.28,155.10 289.88,152.92 290.49,152.18 291.30,151.68 292.32,151.42">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100111100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="1"/>
    </junction>
    <junction id="13" type="priority" x="277.76" y="273.53" incLanes="1019_0 1012_0 -1020_0" intLanes=":13_0_0 :13_1_0 :13_2_0 :13_3_0 :13_4_0 :13_5_0" shape="281.47,266.28 275.09,265.84 274.49,267.98 273.89,268.67 273.08,269.11 272.07,269.29 270.86,269.21 269.87,275.53 271.98,276.31 272.63,276.97 273.00,277.82 273.10,278.84 272.93,280.05 279.16,281.51 279.91,278.32 280.43,275.94 280.78,273.97 281.03,271.98 281.24,269.56">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="14" type="priority" x="275.06" y="391.73" incLanes="-1021_0 1020_0 1014_0 -1022_0" intLanes=":14_0_0 :14_1_0 :14_2_0 :14_3_0 :14_4_0 :14_5_0 :14_6_0 :14_7_0 :14_8_0 :14_9_0 :14_10_0 :14_11_0" shape="280.92,397.54 283.32,391.61 280.18,389.77 278.98,388.57 278.02,387.19 277.31,385.61 276.84,383.85 270.55,385.04 270.37,387.29 269.78,388.15 268.85,388.82 267.58,389.31 265.98,389.62 266.76,395.98 268.85,396.13 269.48,396.57 269.83,397.26 269.90,398.18 269.69,399.35 275.87,401.02 277.03,398.42 277.80,397.66 278.71,397.26 279.75,397.22">
        <request index="0"  response="000100000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000000" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110111000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="15" type="priority" x="243.66" y="521.71" incLanes="-1023_0 1022_0 1015_0" intLanes=":15_0_0 :15_1_0 :15_2_0 :15_6_0 :15_4_0 :15_5_0" shape="252.29,524.44 251.94,518.05 249.87,517.66 249.27,517.05 248.97,516.18 248.96,515.04 249.25,513.62 243.09,511.89 242.16,513.73 241.55,514.10 240.84,514.10 240.02,513.73 239.10,513.00 234.70,517.65 237.35,519.87 240.10,521.66 242.98,523.01 245.97,523.93 249.07,524.40">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="16" type="priority" x="368.19" y="34.01" incLanes="-1025_0 -1024_0 1016_0" intLanes=":16_0_0 :16_1_0 :16_2_0 :16_3_0 :16_4_0 :16_5_0" shape="365.81,41.67 372.17,40.97 372.37,38.73 372.84,37.93 373.56,37.33 374.52,36.94 375.73,36.75 375.33,30.36 372.80,30.52 370.91,30.60 369.34,30.55 367.80,30.30 365.99,29.79 363.60,28.98 361.45,35.01 363.61,36.35 364.43,37.34 365.06,38.57 365.52,40.01">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="17" type="priority" x="380.15" y="143.14" incLanes="-1027_0 -1026_0 1025_0 1018_0" intLanes=":17_0_0 :17_1_0 :17_12_0 :17_3_0 :17_4_0 :17_5_0 :17_6_0 :17_7_0 :17_13_0 :17_9_0 :17_10_0 :17_11_0" shape="378.33,151.68 384.65,150.62 384.72,148.47 385.15,147.75 385.83,147.27 386.77,147.03 387.97,147.02 388.52,140.65 385.42,139.86 384.29,139.12 383.43,138.14 382.84,136.93 382.53,135.48 376.17,136.18 375.97,138.42 375.50,139.23 374.78,139.83 373.82,140.22 372.62,140.41 373.02,146.80 375.59,147.22 376.58,147.88 377.36,148.84 377.95,150.11">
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
    <junction id="18" type="priority" x="400.02" y="262.20" incLanes="1027_0 -1028_0" intLanes=":18_0_0 :18_1_0" shape="403.07,261.03 396.76,262.09 402.99,263.56 403.19,262.63 403.22,262.30 403.21,261.97 403.16,261.57">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="19" type="priority" x="367.48" y="400.34" incLanes="-1029_0 1028_0 1021_0 -1030_0" intLanes=":19_0_0 :19_1_0 :19_2_0 :19_3_0 :19_4_0 :19_12_0 :19_6_0 :19_7_0 :19_8_0 :19_9_0 :19_10_0 :19_13_0" shape="375.07,404.00 375.45,397.61 373.34,397.05 372.69,396.46 372.31,395.67 372.21,394.68 372.38,393.48 366.15,392.01 364.76,395.25 363.67,396.51 362.33,397.51 360.74,398.28 358.88,398.80 360.14,405.07 362.29,405.08 363.03,405.48 363.53,406.15 363.80,407.08 363.85,408.28 370.24,408.62 370.89,405.93 371.58,405.02 372.50,404.39 373.67,404.05">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000111000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="2" type="priority" x="0.00" y="147.63" incLanes="-1003_0 -1002_0 1001_0" intLanes=":2_0_0 :2_1_0 :2_2_0 :2_3_0 :2_4_0 :2_5_0" shape="2.05,156.67 7.42,153.19 6.79,151.21 7.09,150.41 7.80,149.74 8.92,149.19 10.45,148.78 9.18,142.50 7.17,142.54 6.62,142.18 6.38,141.57 6.43,140.71 6.79,139.60 0.88,137.15 -0.33,140.70 -0.98,144.12 -1.07,147.44 -0.59,150.63 0.45,153.71">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="20" type="priority" x="369.89" y="504.63" incLanes="1035_0 1030_0 1023_0" intLanes=":20_0_0 :20_1_0 :20_2_0 :20_3_0 :20_4_0 :20_5_0" shape="377.56,506.83 376.71,500.49 374.47,500.34 373.64,499.89 373.01,499.19 372.58,498.24 372.35,497.04 365.98,497.67 365.79,500.23 365.34,501.21 364.64,501.99 363.70,502.58 362.52,502.96 363.88,509.21">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="21" type="priority" x="517.05" y="24.86" incLanes="1024_0 -1032_0" intLanes=":21_0_0 :21_1_0" shape="512.33,21.94 512.72,28.33 518.87,30.09 519.39,27.45 519.26,25.32 518.49,23.70 517.08,22.60 515.02,22.01">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="22" type="traffic_light" x="493.34" y="154.80" incLanes="-1033_0 1032_0 1026_0" intLanes=":22_0_0 :22_1_0 :22_2_0 :22_6_0 :22_4_0 :22_5_0" shape="491.78,161.37 497.97,159.72 497.32,157.17 496.94,155.25 496.78,153.64 496.79,152.01 496.93,150.05 497.16,147.42 490.78,146.90 490.17,149.01 489.56,149.67 488.76,150.05 487.75,150.17 486.55,150.01 485.16,156.26 488.38,157.38 489.61,158.16 490.59,159.08 491.31,160.15">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="23" type="priority" x="519.79" y="253.96" incLanes="1033_0 -1034_0" intLanes=":23_0_0 :23_1_0" shape="522.68,252.38 516.50,254.02 522.74,255.42 522.96,254.30 522.98,253.89 522.94,253.49 522.84,253.01">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="24" type="right_before_left" x="485.43" y="407.41" incLanes="1034_0 1029_0 1031_0" intLanes=":24_0_0 :24_1_0 :24_2_0 :24_3_0 :24_4_0 :24_5_0" shape="490.02,401.55 483.77,400.15 482.64,402.28 481.66,402.99 480.40,403.46 478.87,403.70 477.07,403.70 476.69,410.09 478.73,410.63 479.28,411.19 479.53,411.93 479.47,412.87 479.09,414.00 484.97,416.54 486.31,413.44 487.29,411.14 488.02,409.21 488.64,407.25 489.26,404.83">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="3" type="right_before_left" x="26.67" y="242.00" incLanes="-1004_0 1003_0 -1005_0" intLanes=":3_0_0 :3_1_0 :3_2_0 :3_3_0 :3_4_0 :3_5_0" shape="34.97,243.84 33.91,237.53 31.73,237.46 30.97,237.03 30.45,236.34 30.14,235.40 30.06,234.20 23.67,234.04 23.61,236.69 23.55,238.67 23.40,240.29 23.08,241.88 22.49,243.76 21.56,246.23 27.52,248.57 29.00,246.39 30.11,245.53 31.48,244.82 33.10,244.25">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="4" type="traffic_light" x="19.74" y="375.42" incLanes="-1007_0 1005_0" intLanes=":4_0_0 :4_1_0" shape="16.76,376.59 22.79,374.46 16.62,376.17">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="6" type="priority" x="169.12" y="38.14" incLanes="-1008_0 1000_0 -1009_0" intLanes=":6_0_0 :6_1_0 :6_2_0 :6_6_0 :6_4_0 :6_5_0" shape="175.02,41.68 175.39,35.29 172.60,35.11 170.55,34.90 168.86,34.62 167.20,34.22 165.21,33.64 162.53,32.83 160.70,38.97 162.63,40.00 163.13,40.72 163.31,41.57 163.18,42.56 162.74,43.68 168.45,46.57 170.33,43.75 171.38,42.79 172.52,42.12 173.73,41.75">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="7" type="traffic_light" x="139.13" y="123.21" incLanes="-1010_0 1009_0 1002_0 -1011_0" intLanes=":7_0_0 :7_1_0 :7_12_0 :7_3_0 :7_4_0 :7_13_0 :7_6_0 :7_7_0 :7_14_0 :7_9_0 :7_10_0 :7_15_0" shape="146.76,126.74 147.03,120.35 144.90,119.82 144.24,119.24 143.84,118.46 143.72,117.46 143.86,116.26 137.59,114.95 136.39,117.82 135.42,118.84 134.21,119.58 132.76,120.05 131.06,120.24 131.24,126.63 133.38,127.01 134.05,127.53 134.46,128.28 134.61,129.25 134.49,130.45 140.78,131.65 141.88,128.83 142.76,127.86 143.87,127.19 145.20,126.82">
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
    <junction id="8" type="priority" x="114.54" y="252.32" incLanes="-1013_0 -1012_0 1011_0 1004_0" intLanes=":8_0_0 :8_1_0 :8_2_0 :8_3_0 :8_4_0 :8_5_0 :8_6_0 :8_7_0 :8_8_0 :8_9_0 :8_10_0 :8_11_0" shape="112.11,260.49 118.48,259.88 118.71,257.71 119.19,256.99 119.91,256.52 120.87,256.29 122.08,256.30 122.73,249.93 120.38,249.20 119.64,248.50 119.19,247.58 119.04,246.45 119.17,245.09 112.88,243.89 112.06,245.90 111.40,246.45 110.58,246.69 109.60,246.63 108.45,246.26 105.96,252.16 109.12,254.13 110.28,255.42 111.17,256.91 111.78,258.60">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="000000000000" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000100000" foes="000000100010" cont="0"/>
        <request index="10" response="000111100000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="9" type="priority" x="128.21" y="394.01" incLanes="-1014_0 1013_0" intLanes=":9_0_0 :9_1_0" shape="131.35,397.10 131.11,390.70 124.74,391.32 125.73,394.63 126.68,395.77 127.94,396.56 129.49,397.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":12_12_0" type="internal" x="289.59" y="148.70" incLanes=":12_2_0 1010_0" intLanes=":12_4_0 :12_5_0 :12_6_0 :12_7_0 :12_10_0 :12_11_0"/>
    <junction id=":12_13_0" type="internal" x="286.56" y="143.35" incLanes=":12_5_0 -1019_0" intLanes=":12_1_0 :12_2_0 :12_7_0 :12_8_0 :12_9_0 :12_10_0"/>
    <junction id=":12_14_0" type="internal" x="282.53" y="145.37" incLanes=":12_8_0 -1018_0" intLanes=":12_0_0 :12_1_0 :12_4_0 :12_5_0 :12_10_0 :12_11_0"/>
    <junction id=":12_15_0" type="internal" x="285.27" y="151.14" incLanes=":12_11_0 1017_0" intLanes=":12_1_0 :12_2_0 :12_3_0 :12_4_0 :12_7_0 :12_8_0"/>
    <junction id=":15_6_0" type="internal" x="246.64" y="515.66" incLanes=":15_3_0 -1023_0" intLanes=":15_0_0 :15_1_0 :15_5_0"/>
    <junction id=":17_12_0" type="internal" x="379.90" y="146.88" incLanes=":17_2_0 1025_0" intLanes=":17_4_0 :17_5_0 :17_6_0 :17_7_0 :17_10_0 :17_11_0"/>
    <junction id=":17_13_0" type="internal" x="380.81" y="139.62" incLanes=":17_8_0 -1027_0" intLanes=":17_0_0 :17_1_0 :17_4_0 :17_5_0 :17_10_0 :17_11_0"/>
    <junction id=":19_12_0" type="internal" x="369.38" y="396.99" incLanes=":19_5_0 -1030_0" intLanes=":19_1_0 :19_2_0 :19_7_0 :19_8_0 :19_9_0 :19_10_0"/>
    <junction id=":19_13_0" type="internal" x="366.45" y="403.86" incLanes=":19_11_0 1028_0" intLanes=":19_1_0 :19_2_0 :19_3_0 :19_4_0 :19_7_0 :19_8_0"/>
    <junction id=":22_6_0" type="internal" x="494.68" y="151.17" incLanes=":22_3_0 -1033_0" intLanes=":22_0_0 :22_1_0 :22_5_0"/>
    <junction id=":6_6_0" type="internal" x="165.79" y="36.09" incLanes=":6_3_0 -1008_0" intLanes=":6_0_0 :6_1_0 :6_5_0"/>
    <junction id=":7_12_0" type="internal" x="142.92" y="124.41" incLanes=":7_2_0 1002_0" intLanes=":7_4_0 :7_5_0 :7_6_0 :7_7_0 :7_10_0 :7_11_0"/>
    <junction id=":7_13_0" type="internal" x="140.82" y="119.91" incLanes=":7_5_0 -1011_0" intLanes=":7_1_0 :7_2_0 :7_7_0 :7_8_0 :7_9_0 :7_10_0"/>
    <junction id=":7_14_0" type="internal" x="135.60" y="122.48" incLanes=":7_8_0 -1010_0" intLanes=":7_0_0 :7_1_0 :7_4_0 :7_5_0 :7_10_0 :7_11_0"/>
    <junction id=":7_15_0" type="internal" x="137.57" y="126.54" incLanes=":7_11_0 1009_0" intLanes=":7_1_0 :7_2_0 :7_3_0 :7_4_0 :7_7_0 :7_8_0"/>

    <connection from="-1000" to="1001" fromLane="0" toLane="0" via=":1_0_0" tl="1" linkIndex="0" dir="r" state="O"/>
    <connection from="-1001" to="1000" fromLane="0" toLane="0" via=":1_1_0" tl="1" linkIndex="1" dir="l" state="O"/>
    <connection from="-1002" to="1003" fromLane="0" toLane="0" via=":2_2_0" dir="r" state="M"/>
    <connection from="-1002" to="-1001" fromLane="0" toLane="0" via=":2_3_0" dir="l" state="M"/>
    <connection from="-1003" to="-1001" fromLane="0" toLane="0" via=":2_0_0" dir="L" state="m"/>
    <connection from="-1003" to="1002" fromLane="0" toLane="0" via=":2_1_0" dir="l" state="m"/>
    <connection from="-1004" to="1005" fromLane="0" toLane="0" via=":3_0_0" dir="r" state="M"/>
    <connection from="-1004" to="-1003" fromLane="0" toLane="0" via=":3_1_0" dir="l" state="="/>
    <connection from="-1005" to="-1003" fromLane="0" toLane="0" via=":3_4_0" dir="s" state="M"/>
    <connection from="-1005" to="1004" fromLane="0" toLane="0" via=":3_5_0" dir="l" state="="/>
    <connection from="-1007" to="-1005" fromLane="0" toLane="0" via=":4_0_0" tl="4" linkIndex="0" dir="s" state="O"/>
    <connection from="-1008" to="1009" fromLane="0" toLane="0" via=":6_0_0" dir="r" state="M"/>
    <connection from="-1008" to="-1000" fromLane="0" toLane="0" via=":6_1_0" dir="s" state="M"/>
    <connection from="-1009" to="-1000" fromLane="0" toLane="0" via=":6_4_0" dir="r" state="m"/>
    <connection from="-1009" to="1008" fromLane="0" toLane="0" via=":6_5_0" dir="l" state="m"/>
    <connection from="-1010" to="1011" fromLane="0" toLane="0" via=":7_0_0" tl="7" linkIndex="0" dir="r" state="o"/>
    <connection from="-1010" to="-1002" fromLane="0" toLane="0" via=":7_1_0" tl="7" linkIndex="1" dir="s" state="o"/>
    <connection from="-1010" to="-1009" fromLane="0" toLane="0" via=":7_2_0" tl="7" linkIndex="2" dir="l" state="o"/>
    <connection from="-1011" to="-1002" fromLane="0" toLane="0" via=":7_9_0" tl="7" linkIndex="9" dir="r" state="O"/>
    <connection from="-1011" to="-1009" fromLane="0" toLane="0" via=":7_10_0" tl="7" linkIndex="10" dir="s" state="O"/>
    <connection from="-1011" to="1010" fromLane="0" toLane="0" via=":7_11_0" tl="7" linkIndex="11" dir="l" state="o"/>
    <connection from="-1012" to="1013" fromLane="0" toLane="0" via=":8_3_0" dir="r" state="M"/>
    <connection from="-1012" to="-1004" fromLane="0" toLane="0" via=":8_4_0" dir="s" state="M"/>
    <connection from="-1012" to="-1011" fromLane="0" toLane="0" via=":8_5_0" dir="l" state="M"/>
    <connection from="-1013" to="-1004" fromLane="0" toLane="0" via=":8_0_0" dir="r" state="m"/>
    <connection from="-1013" to="-1011" fromLane="0" toLane="0" via=":8_1_0" dir="s" state="m"/>
    <connection from="-1013" to="1012" fromLane="0" toLane="0" via=":8_2_0" dir="l" state="m"/>
    <connection from="-1014" to="-1013" fromLane="0" toLane="0" via=":9_0_0" dir="l" state="M"/>
    <connection from="-1015" to="-1007" fromLane="0" toLane="0" via=":10_0_0" tl="10" linkIndex="0" dir="s" state="O"/>
    <connection from="-1016" to="1017" fromLane="0" toLane="0" via=":11_2_0" dir="r" state="m"/>
    <connection from="-1016" to="-1008" fromLane="0" toLane="0" via=":11_3_0" dir="R" state="m"/>
    <connection from="-1017" to="-1008" fromLane="0" toLane="0" via=":11_0_0" dir="r" state="M"/>
    <connection from="-1017" to="1016" fromLane="0" toLane="0" via=":11_1_0" dir="l" state="m"/>
    <connection from="-1018" to="1019" fromLane="0" toLane="0" via=":12_0_0" tl="12" linkIndex="0" dir="r" state="O"/>
    <connection from="-1018" to="-1010" fromLane="0" toLane="0" via=":12_1_0" tl="12" linkIndex="1" dir="s" state="O"/>
    <connection from="-1018" to="-1017" fromLane="0" toLane="0" via=":12_2_0" tl="12" linkIndex="2" dir="l" state="o"/>
    <connection from="-1019" to="-1010" fromLane="0" toLane="0" via=":12_9_0" tl="12" linkIndex="9" dir="r" state="o"/>
    <connection from="-1019" to="-1017" fromLane="0" toLane="0" via=":12_10_0" tl="12" linkIndex="10" dir="s" state="o"/>
    <connection from="-1019" to="1018" fromLane="0" toLane="0" via=":12_11_0" tl="12" linkIndex="11" dir="l" state="o"/>
    <connection from="-1020" to="-1012" fromLane="0" toLane="0" via=":13_4_0" dir="r" state="M"/>
    <connection from="-1020" to="-1019" fromLane="0" toLane="0" via=":13_5_0" dir="s" state="m"/>
    <connection from="-1021" to="1022" fromLane="0" toLane="0" via=":14_0_0" dir="r" state="m"/>
    <connection from="-1021" to="-1014" fromLane="0" toLane="0" via=":14_1_0" dir="s" state="m"/>
    <connection from="-1021" to="-1020" fromLane="0" toLane="0" via=":14_2_0" dir="l" state="m"/>
    <connection from="-1022" to="-1014" fromLane="0" toLane="0" via=":14_9_0" dir="r" state="M"/>
    <connection from="-1022" to="-1020" fromLane="0" toLane="0" via=":14_10_0" dir="s" state="m"/>
    <connection from="-1022" to="1021" fromLane="0" toLane="0" via=":14_11_0" dir="l" state="m"/>
    <connection from="-1023" to="-1015" fromLane="0" toLane="0" via=":15_0_0" dir="L" state="M"/>
    <connection from="-1023" to="-1022" fromLane="0" toLane="0" via=":15_1_0" dir="l" state="M"/>
    <connection from="-1024" to="1025" fromLane="0" toLane="0" via=":16_2_0" dir="r" state="M"/>
    <connection from="-1024" to="-1016" fromLane="0" toLane="0" via=":16_3_0" dir="s" state="m"/>
    <connection from="-1025" to="-1016" fromLane="0" toLane="0" via=":16_0_0" dir="r" state="M"/>
    <connection from="-1025" to="1024" fromLane="0" toLane="0" via=":16_1_0" dir="l" state="M"/>
    <connection from="-1026" to="1027" fromLane="0" toLane="0" via=":17_3_0" dir="r" state="m"/>
    <connection from="-1026" to="-1018" fromLane="0" toLane="0" via=":17_4_0" dir="s" state="m"/>
    <connection from="-1026" to="-1025" fromLane="0" toLane="0" via=":17_5_0" dir="l" state="m"/>
    <connection from="-1027" to="-1018" fromLane="0" toLane="0" via=":17_0_0" dir="r" state="M"/>
    <connection from="-1027" to="-1025" fromLane="0" toLane="0" via=":17_1_0" dir="s" state="M"/>
    <connection from="-1027" to="1026" fromLane="0" toLane="0" via=":17_2_0" dir="l" state="m"/>
    <connection from="-1028" to="-1027" fromLane="0" toLane="0" via=":18_1_0" dir="s" state="M"/>
    <connection from="-1029" to="1030" fromLane="0" toLane="0" via=":19_0_0" dir="r" state="m"/>
    <connection from="-1029" to="-1021" fromLane="0" toLane="0" via=":19_1_0" dir="s" state="m"/>
    <connection from="-1029" to="-1028" fromLane="0" toLane="0" via=":19_2_0" dir="l" state="m"/>
    <connection from="-1030" to="-1021" fromLane="0" toLane="0" via=":19_9_0" dir="r" state="M"/>
    <connection from="-1030" to="-1028" fromLane="0" toLane="0" via=":19_10_0" dir="s" state="M"/>
    <connection from="-1030" to="1029" fromLane="0" toLane="0" via=":19_11_0" dir="l" state="m"/>
    <connection from="-1032" to="-1024" fromLane="0" toLane="0" via=":21_1_0" dir="r" state="M"/>
    <connection from="-1033" to="-1026" fromLane="0" toLane="0" via=":22_0_0" tl="22" linkIndex="0" dir="r" state="O"/>
    <connection from="-1033" to="-1032" fromLane="0" toLane="0" via=":22_1_0" tl="22" linkIndex="1" dir="s" state="O"/>
    <connection from="-1034" to="-1033" fromLane="0" toLane="0" via=":23_1_0" dir="s" state="M"/>
    <connection from="1000" to="1008" fromLane="0" toLane="0" via=":6_2_0" dir="s" state="M"/>
    <connection from="1000" to="1009" fromLane="0" toLane="0" via=":6_3_0" dir="l" state="m"/>
    <connection from="1001" to="1002" fromLane="0" toLane="0" via=":2_4_0" dir="r" state="M"/>
    <connection from="1001" to="1003" fromLane="0" toLane="0" via=":2_5_0" dir="R" state="m"/>
    <connection from="1002" to="-1009" fromLane="0" toLane="0" via=":7_6_0" tl="7" linkIndex="6" dir="r" state="o"/>
    <connection from="1002" to="1010" fromLane="0" toLane="0" via=":7_7_0" tl="7" linkIndex="7" dir="s" state="o"/>
    <connection from="1002" to="1011" fromLane="0" toLane="0" via=":7_8_0" tl="7" linkIndex="8" dir="l" state="o"/>
    <connection from="1003" to="1004" fromLane="0" toLane="0" via=":3_2_0" dir="r" state="M"/>
    <connection from="1003" to="1005" fromLane="0" toLane="0" via=":3_3_0" dir="s" state="="/>
    <connection from="1004" to="-1011" fromLane="0" toLane="0" via=":8_9_0" dir="r" state="m"/>
    <connection from="1004" to="1012" fromLane="0" toLane="0" via=":8_10_0" dir="s" state="m"/>
    <connection from="1004" to="1013" fromLane="0" toLane="0" via=":8_11_0" dir="l" state="m"/>
    <connection from="1005" to="1006" fromLane="0" toLane="0" via=":4_1_0" tl="4" linkIndex="1" dir="s" state="O"/>
    <connection from="1006" to="1015" fromLane="0" toLane="0" via=":10_1_0" tl="10" linkIndex="1" dir="s" state="O"/>
    <connection from="1008" to="1016" fromLane="0" toLane="0" via=":11_4_0" dir="L" state="M"/>
    <connection from="1008" to="1017" fromLane="0" toLane="0" via=":11_5_0" dir="l" state="M"/>
    <connection from="1009" to="1010" fromLane="0" toLane="0" via=":7_3_0" tl="7" linkIndex="3" dir="r" state="O"/>
    <connection from="1009" to="1011" fromLane="0" toLane="0" via=":7_4_0" tl="7" linkIndex="4" dir="s" state="O"/>
    <connection from="1009" to="-1002" fromLane="0" toLane="0" via=":7_5_0" tl="7" linkIndex="5" dir="l" state="o"/>
    <connection from="1010" to="-1017" fromLane="0" toLane="0" via=":12_6_0" tl="12" linkIndex="6" dir="r" state="O"/>
    <connection from="1010" to="1018" fromLane="0" toLane="0" via=":12_7_0" tl="12" linkIndex="7" dir="s" state="O"/>
    <connection from="1010" to="1019" fromLane="0" toLane="0" via=":12_8_0" tl="12" linkIndex="8" dir="l" state="o"/>
    <connection from="1011" to="1012" fromLane="0" toLane="0" via=":8_6_0" dir="r" state="M"/>
    <connection from="1011" to="1013" fromLane="0" toLane="0" via=":8_7_0" dir="s" state="m"/>
    <connection from="1011" to="-1004" fromLane="0" toLane="0" via=":8_8_0" dir="l" state="m"/>
    <connection from="1012" to="-1019" fromLane="0" toLane="0" via=":13_2_0" dir="r" state="M"/>
    <connection from="1012" to="1020" fromLane="0" toLane="0" via=":13_3_0" dir="l" state="M"/>
    <connection from="1013" to="1014" fromLane="0" toLane="0" via=":9_1_0" dir="r" state="M"/>
    <connection from="1014" to="-1020" fromLane="0" toLane="0" via=":14_6_0" dir="r" state="M"/>
    <connection from="1014" to="1021" fromLane="0" toLane="0" via=":14_7_0" dir="s" state="M"/>
    <connection from="1014" to="1022" fromLane="0" toLane="0" via=":14_8_0" dir="l" state="M"/>
    <connection from="1015" to="-1022" fromLane="0" toLane="0" via=":15_4_0" dir="r" state="m"/>
    <connection from="1015" to="1023" fromLane="0" toLane="0" via=":15_5_0" dir="R" state="m"/>
    <connection from="1016" to="1024" fromLane="0" toLane="0" via=":16_4_0" dir="s" state="m"/>
    <connection from="1016" to="1025" fromLane="0" toLane="0" via=":16_5_0" dir="l" state="m"/>
    <connection from="1017" to="1018" fromLane="0" toLane="0" via=":12_3_0" tl="12" linkIndex="3" dir="r" state="o"/>
    <connection from="1017" to="1019" fromLane="0" toLane="0" via=":12_4_0" tl="12" linkIndex="4" dir="s" state="o"/>
    <connection from="1017" to="-1010" fromLane="0" toLane="0" via=":12_5_0" tl="12" linkIndex="5" dir="l" state="o"/>
    <connection from="1018" to="-1025" fromLane="0" toLane="0" via=":17_9_0" dir="r" state="m"/>
    <connection from="1018" to="1026" fromLane="0" toLane="0" via=":17_10_0" dir="s" state="m"/>
    <connection from="1018" to="1027" fromLane="0" toLane="0" via=":17_11_0" dir="l" state="m"/>
    <connection from="1019" to="1020" fromLane="0" toLane="0" via=":13_0_0" dir="s" state="m"/>
    <connection from="1019" to="-1012" fromLane="0" toLane="0" via=":13_1_0" dir="l" state="m"/>
    <connection from="1020" to="1021" fromLane="0" toLane="0" via=":14_3_0" dir="r" state="m"/>
    <connection from="1020" to="1022" fromLane="0" toLane="0" via=":14_4_0" dir="s" state="m"/>
    <connection from="1020" to="-1014" fromLane="0" toLane="0" via=":14_5_0" dir="l" state="m"/>
    <connection from="1021" to="-1028" fromLane="0" toLane="0" via=":19_6_0" dir="r" state="m"/>
    <connection from="1021" to="1029" fromLane="0" toLane="0" via=":19_7_0" dir="s" state="m"/>
    <connection from="1021" to="1030" fromLane="0" toLane="0" via=":19_8_0" dir="l" state="m"/>
    <connection from="1022" to="1023" fromLane="0" toLane="0" via=":15_2_0" dir="r" state="M"/>
    <connection from="1022" to="-1015" fromLane="0" toLane="0" via=":15_3_0" dir="l" state="m"/>
    <connection from="1023" to="-1030" fromLane="0" toLane="0" via=":20_4_0" dir="r" state="M"/>
    <connection from="1023" to="1031" fromLane="0" toLane="0" via=":20_5_0" dir="s" state="m"/>
    <connection from="1024" to="1032" fromLane="0" toLane="0" via=":21_0_0" dir="l" state="M"/>
    <connection from="1025" to="1026" fromLane="0" toLane="0" via=":17_6_0" dir="r" state="M"/>
    <connection from="1025" to="1027" fromLane="0" toLane="0" via=":17_7_0" dir="s" state="M"/>
    <connection from="1025" to="-1018" fromLane="0" toLane="0" via=":17_8_0" dir="l" state="m"/>
    <connection from="1026" to="-1032" fromLane="0" toLane="0" via=":22_4_0" tl="22" linkIndex="4" dir="r" state="o"/>
    <connection from="1026" to="1033" fromLane="0" toLane="0" via=":22_5_0" tl="22" linkIndex="5" dir="l" state="o"/>
    <connection from="1027" to="1028" fromLane="0" toLane="0" via=":18_0_0" dir="s" state="M"/>
    <connection from="1028" to="1029" fromLane="0" toLane="0" via=":19_3_0" dir="r" state="M"/>
    <connection from="1028" to="1030" fromLane="0" toLane="0" via=":19_4_0" dir="s" state="M"/>
    <connection from="1028" to="-1021" fromLane="0" toLane="0" via=":19_5_0" dir="l" state="m"/>
    <connection from="1029" to="-1034" fromLane="0" toLane="0" via=":24_2_0" dir="r" state="M"/>
    <connection from="1029" to="1035" fromLane="0" toLane="0" via=":24_3_0" dir="l" state="="/>
    <connection from="1030" to="1031" fromLane="0" toLane="0" via=":20_2_0" dir="r" state="M"/>
    <connection from="1030" to="-1023" fromLane="0" toLane="0" via=":20_3_0" dir="l" state="M"/>
    <connection from="1031" to="-1029" fromLane="0" toLane="0" via=":24_4_0" dir="r" state="M"/>
    <connection from="1031" to="-1034" fromLane="0" toLane="0" via=":24_5_0" dir="s" state="="/>
    <connection from="1032" to="1033" fromLane="0" toLane="0" via=":22_2_0" tl="22" linkIndex="2" dir="s" state="O"/>
    <connection from="1032" to="-1026" fromLane="0" toLane="0" via=":22_3_0" tl="22" linkIndex="3" dir="l" state="o"/>
    <connection from="1033" to="1034" fromLane="0" toLane="0" via=":23_0_0" dir="s" state="M"/>
    <connection from="1034" to="1035" fromLane="0" toLane="0" via=":24_0_0" dir="s" state="M"/>
    <connection from="1034" to="-1029" fromLane="0" toLane="0" via=":24_1_0" dir="l" state="="/>
    <connection from="1035" to="-1023" fromLane="0" toLane="0" via=":20_0_0" dir="s" state="m"/>
    <connection from="1035" to="-1030" fromLane="0" toLane="0" via=":20_1_0" dir="l" state="m"/>

    <connection from=":1_0" to="1001" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_1" to="1000" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":10_0" to="-1007" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_1" to="1015" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_0" to="-1008" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11_1" to="1016" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11_2" to="1017" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11_3" to="-1008" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":11_4" to="1016" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":11_5" to="1017" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":12_0" to="1019" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12_1" to="-1010" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_2" to="-1017" fromLane="0" toLane="0" via=":12_12_0" dir="l" state="m"/>
    <connection from=":12_12" to="-1017" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":12_3" to="1018" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12_4" to="1019" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_5" to="-1010" fromLane="0" toLane="0" via=":12_13_0" dir="l" state="m"/>
    <connection from=":12_13" to="-1010" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":12_6" to="-1017" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12_7" to="1018" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_8" to="1019" fromLane="0" toLane="0" via=":12_14_0" dir="l" state="m"/>
    <connection from=":12_14" to="1019" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":12_9" to="-1010" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12_10" to="-1017" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_11" to="1018" fromLane="0" toLane="0" via=":12_15_0" dir="l" state="m"/>
    <connection from=":12_15" to="1018" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13_0" to="1020" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_1" to="-1012" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13_2" to="-1019" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13_3" to="1020" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13_4" to="-1012" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13_5" to="-1019" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_0" to="1022" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14_1" to="-1014" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_2" to="-1020" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":14_3" to="1021" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14_4" to="1022" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_5" to="-1014" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":14_6" to="-1020" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14_7" to="1021" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_8" to="1022" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":14_9" to="-1014" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14_10" to="-1020" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_11" to="1021" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":15_0" to="-1015" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":15_1" to="-1022" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":15_2" to="1023" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15_3" to="-1015" fromLane="0" toLane="0" via=":15_6_0" dir="l" state="m"/>
    <connection from=":15_6" to="-1015" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":15_4" to="-1022" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15_5" to="1023" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":16_0" to="-1016" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_1" to="1024" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":16_2" to="1025" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_3" to="-1016" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_4" to="1024" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_5" to="1025" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":17_0" to="-1018" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":17_1" to="-1025" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_2" to="1026" fromLane="0" toLane="0" via=":17_12_0" dir="l" state="m"/>
    <connection from=":17_12" to="1026" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":17_3" to="1027" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":17_4" to="-1018" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_5" to="-1025" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":17_6" to="1026" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":17_7" to="1027" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_8" to="-1018" fromLane="0" toLane="0" via=":17_13_0" dir="l" state="m"/>
    <connection from=":17_13" to="-1018" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":17_9" to="-1025" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":17_10" to="1026" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_11" to="1027" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":18_0" to="1028" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":18_1" to="-1027" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_0" to="1030" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_1" to="-1021" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_2" to="-1028" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":19_3" to="1029" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_4" to="1030" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_5" to="-1021" fromLane="0" toLane="0" via=":19_12_0" dir="l" state="m"/>
    <connection from=":19_12" to="-1021" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":19_6" to="-1028" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_7" to="1029" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_8" to="1030" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":19_9" to="-1021" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_10" to="-1028" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_11" to="1029" fromLane="0" toLane="0" via=":19_13_0" dir="l" state="m"/>
    <connection from=":19_13" to="1029" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_0" to="-1001" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":2_1" to="1002" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_2" to="1003" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_3" to="-1001" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_4" to="1002" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_5" to="1003" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":20_0" to="-1023" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20_1" to="-1030" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":20_2" to="1031" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":20_3" to="-1023" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":20_4" to="-1030" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":20_5" to="1031" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21_0" to="1032" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":21_1" to="-1024" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":22_0" to="-1026" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":22_1" to="-1032" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_2" to="1033" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_3" to="-1026" fromLane="0" toLane="0" via=":22_6_0" dir="l" state="m"/>
    <connection from=":22_6" to="-1026" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":22_4" to="-1032" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":22_5" to="1033" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":23_0" to="1034" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23_1" to="-1033" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24_0" to="1035" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24_1" to="-1029" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":24_2" to="-1034" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":24_3" to="1035" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":24_4" to="-1029" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":24_5" to="-1034" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_0" to="1005" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3_1" to="-1003" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3_2" to="1004" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3_3" to="1005" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_4" to="-1003" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_5" to="1004" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_0" to="-1005" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_1" to="1006" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_0" to="1009" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_1" to="-1000" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_2" to="1008" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_3" to="1009" fromLane="0" toLane="0" via=":6_6_0" dir="l" state="m"/>
    <connection from=":6_6" to="1009" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6_4" to="-1000" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_5" to="1008" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":7_0" to="1011" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":7_1" to="-1002" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_2" to="-1009" fromLane="0" toLane="0" via=":7_12_0" dir="l" state="m"/>
    <connection from=":7_12" to="-1009" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":7_3" to="1010" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":7_4" to="1011" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_5" to="-1002" fromLane="0" toLane="0" via=":7_13_0" dir="l" state="m"/>
    <connection from=":7_13" to="-1002" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":7_6" to="-1009" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":7_7" to="1010" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_8" to="1011" fromLane="0" toLane="0" via=":7_14_0" dir="l" state="m"/>
    <connection from=":7_14" to="1011" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":7_9" to="-1002" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":7_10" to="-1009" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_11" to="1010" fromLane="0" toLane="0" via=":7_15_0" dir="l" state="m"/>
    <connection from=":7_15" to="1010" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":8_0" to="-1004" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_1" to="-1011" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_2" to="1012" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":8_3" to="1013" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_4" to="-1004" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_5" to="-1011" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":8_6" to="1012" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_7" to="1013" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_8" to="-1004" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":8_9" to="-1011" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_10" to="1012" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_11" to="1013" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9_0" to="-1013" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9_1" to="1014" fromLane="0" toLane="0" dir="r" state="M"/>

</net>
