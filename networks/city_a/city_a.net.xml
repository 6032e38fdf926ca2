<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16 14:37:41 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <osm-files value="city_a.osm"/>
    </input>

    <output>
        <output-file value="city_a.net.xml"/>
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

    <location netOffset="-682811.52,-4929959.75" convBoundary="0.00,0.00,520.92,528.61" origBoundary="11.299703,44.499754,11.306162,44.504456" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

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
        <lane id=":1_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.11" length="6.82" shape="13.98,42.06 14.12,40.23 14.79,38.80 15.98,37.75 17.69,37.10"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="3.92" length="2.27" shape="18.41,40.22 17.84,40.43 17.45,40.78 17.22,41.26 17.18,41.87"/>
    </edge>
    <edge id=":11_0" function="internal">
        <lane id=":11_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.78" length="7.99" shape="267.58,17.08 265.51,17.33 263.85,18.17 262.60,19.58 261.77,21.57"/>
    </edge>
    <edge id=":11_1" function="internal">
        <lane id=":11_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="12.31" shape="267.58,17.08 264.25,16.90 261.47,16.44 258.78,15.57 255.74,14.21"/>
    </edge>
    <edge id=":11_2" function="internal">
        <lane id=":11_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.94" shape="257.14,11.33 259.97,12.64 262.19,13.40 264.51,13.76 267.63,13.88"/>
    </edge>
    <edge id=":11_3" function="internal">
        <lane id=":11_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.06" length="3.49" shape="257.14,11.33 259.89,13.17 260.00,13.32"/>
    </edge>
    <edge id=":11_6" function="internal">
        <lane id=":11_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.06" length="8.87" shape="260.00,13.32 261.58,15.49 262.21,18.29 261.77,21.57"/>
    </edge>
    <edge id=":11_4" function="internal">
        <lane id=":11_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.55" length="7.86" shape="258.69,20.73 258.96,18.64 258.56,16.86 257.49,15.38 255.74,14.21"/>
    </edge>
    <edge id=":11_5" function="internal">
        <lane id=":11_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.26" length="12.25" shape="258.69,20.73 259.96,17.69 261.88,15.54 264.43,14.27 267.63,13.88"/>
    </edge>
    <edge id=":12_0" function="internal">
        <lane id=":12_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.29" length="18.29" shape="269.23,148.62 268.14,144.28 265.92,140.62 262.58,137.61 258.11,135.28"/>
    </edge>
    <edge id=":12_1" function="internal">
        <lane id=":12_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="21.27" shape="269.23,148.62 268.38,143.97 266.91,138.25 265.21,132.59 263.65,128.13"/>
    </edge>
    <edge id=":12_2" function="internal">
        <lane id=":12_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.38" length="3.59" shape="269.23,148.62 269.29,145.03"/>
    </edge>
    <edge id=":12_12" function="internal">
        <lane id=":12_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.38" length="13.70" shape="269.29,145.03 269.31,143.35 271.02,140.44 274.35,139.87 279.30,141.65"/>
    </edge>
    <edge id=":12_3" function="internal">
        <lane id=":12_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="5.61" length="9.32" shape="277.84,144.50 275.17,143.54 273.38,143.85 272.46,145.42 272.41,148.25"/>
    </edge>
    <edge id=":12_4" function="internal">
        <lane id=":12_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="21.79" shape="277.84,144.50 273.53,142.36 268.05,139.73 262.53,137.18 258.11,135.28"/>
    </edge>
    <edge id=":12_5" function="internal">
        <lane id=":12_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="3.99" shape="277.84,144.50 274.64,142.11"/>
    </edge>
    <edge id=":12_13" function="internal">
        <lane id=":12_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="17.90" shape="274.64,142.11 274.00,141.63 269.76,137.20 266.01,132.33 263.65,128.13"/>
    </edge>
    <edge id=":12_6" function="internal">
        <lane id=":12_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="19.72" shape="266.60,126.89 268.73,130.84 271.97,135.16 275.70,139.04 279.30,141.65"/>
    </edge>
    <edge id=":12_7" function="internal">
        <lane id=":12_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="22.17" shape="266.60,126.89 268.20,131.50 269.98,137.46 271.52,143.48 272.41,148.25"/>
    </edge>
    <edge id=":12_8" function="internal">
        <lane id=":12_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.39" length="6.24" shape="266.60,126.89 268.13,132.65 268.05,132.93"/>
    </edge>
    <edge id=":12_14" function="internal">
        <lane id=":12_14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.39" length="12.58" shape="268.05,132.93 267.22,135.96 263.88,136.84 258.11,135.28"/>
    </edge>
    <edge id=":12_9" function="internal">
        <lane id=":12_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="5.44" length="9.46" shape="259.38,132.34 262.28,133.12 263.96,132.68 264.41,131.02 263.65,128.13"/>
    </edge>
    <edge id=":12_10" function="internal">
        <lane id=":12_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="22.00" shape="259.38,132.34 263.83,134.25 269.41,136.83 274.97,139.50 279.30,141.65"/>
    </edge>
    <edge id=":12_11" function="internal">
        <lane id=":12_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="12.26" length="6.70" shape="259.38,132.34 264.60,135.09 265.19,135.62"/>
    </edge>
    <edge id=":12_15" function="internal">
        <lane id=":12_15_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="12.26" length="14.97" shape="265.19,135.62 268.52,138.66 271.12,143.05 272.41,148.25"/>
    </edge>
    <edge id=":13_0" function="internal">
        <lane id=":13_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.30" length="11.10" shape="291.28,275.56 288.79,275.43 286.67,276.42 284.91,278.52 283.50,281.75"/>
    </edge>
    <edge id=":13_1" function="internal">
        <lane id=":13_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.47" shape="291.28,275.56 287.53,274.91 283.63,274.79 279.71,275.08 275.93,275.69"/>
    </edge>
    <edge id=":13_2" function="internal">
        <lane id=":13_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.35" length="14.24" shape="291.28,275.56 287.78,274.17 285.16,272.04 283.40,269.16 282.51,265.54"/>
    </edge>
    <edge id=":13_3" function="internal">
        <lane id=":13_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.05" length="10.36" shape="285.69,265.18 286.34,267.81 287.62,269.90 289.53,271.45 292.08,272.46"/>
    </edge>
    <edge id=":13_4" function="internal">
        <lane id=":13_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="16.81" shape="285.69,265.18 285.81,269.20 285.39,273.54 284.57,277.85 283.50,281.75"/>
    </edge>
    <edge id=":13_5" function="internal">
        <lane id=":13_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.74" length="2.37" shape="285.69,265.18 285.53,267.54"/>
    </edge>
    <edge id=":13_12" function="internal">
        <lane id=":13_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.74" length="13.64" shape="285.53,267.54 285.44,268.97 283.73,271.98 280.56,274.23 275.93,275.69"/>
    </edge>
    <edge id=":13_6" function="internal">
        <lane id=":13_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.39" length="11.18" shape="275.29,272.55 278.68,271.52 281.02,270.01 282.29,268.02 282.51,265.54"/>
    </edge>
    <edge id=":13_7" function="internal">
        <lane id=":13_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="16.90" shape="275.29,272.55 279.30,271.95 283.71,271.67 288.10,271.81 292.08,272.46"/>
    </edge>
    <edge id=":13_8" function="internal">
        <lane id=":13_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.41" length="16.71" shape="275.29,272.55 280.29,272.23 283.32,273.65 284.39,276.82 283.50,281.75"/>
    </edge>
    <edge id=":13_9" function="internal">
        <lane id=":13_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="5.68" length="9.23" shape="280.46,280.77 280.95,278.05 280.36,276.30 278.68,275.51 275.93,275.69"/>
    </edge>
    <edge id=":13_10" function="internal">
        <lane id=":13_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.47" shape="280.46,280.77 281.51,277.08 282.27,273.23 282.65,269.35 282.51,265.54"/>
    </edge>
    <edge id=":13_11" function="internal">
        <lane id=":13_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.65" length="16.02" shape="280.46,280.77 282.45,276.33 285.05,273.47 288.26,272.18 292.08,272.46"/>
    </edge>
    <edge id=":14_0" function="internal">
        <lane id=":14_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.90" length="11.37" shape="257.58,413.09 254.13,413.98 251.61,415.36 250.02,417.24 249.37,419.62"/>
    </edge>
    <edge id=":14_1" function="internal">
        <lane id=":14_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="17.04" shape="257.58,413.09 253.53,413.48 249.06,413.42 244.65,412.87 240.75,411.79"/>
    </edge>
    <edge id=":14_2" function="internal">
        <lane id=":14_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.43" length="5.44" shape="257.58,413.09 252.70,413.22 252.20,412.96"/>
    </edge>
    <edge id=":14_12" function="internal">
        <lane id=":14_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.43" length="10.99" shape="252.20,412.96 249.73,411.70 248.66,408.54 249.50,403.73"/>
    </edge>
    <edge id=":14_3" function="internal">
        <lane id=":14_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="5.73" length="9.19" shape="252.55,404.70 252.08,407.38 252.68,409.15 254.34,410.00 257.07,409.93"/>
    </edge>
    <edge id=":14_4" function="internal">
        <lane id=":14_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.29" shape="252.55,404.70 251.46,408.34 250.52,412.07 249.80,415.85 249.37,419.62"/>
    </edge>
    <edge id=":14_5" function="internal">
        <lane id=":14_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.25" length="15.89" shape="252.55,404.70 250.57,409.04 247.95,411.67 244.67,412.59 240.75,411.79"/>
    </edge>
    <edge id=":14_6" function="internal">
        <lane id=":14_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.82" length="10.51" shape="241.91,408.81 244.38,409.27 246.47,408.57 248.17,406.73 249.50,403.73"/>
    </edge>
    <edge id=":14_7" function="internal">
        <lane id=":14_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.36" shape="241.91,408.81 245.55,409.86 249.39,410.35 253.27,410.35 257.07,409.93"/>
    </edge>
    <edge id=":14_8" function="internal">
        <lane id=":14_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.04" length="3.25" shape="241.91,408.81 244.78,410.34"/>
    </edge>
    <edge id=":14_13" function="internal">
        <lane id=":14_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.04" length="10.92" shape="244.78,410.34 245.38,410.65 247.78,413.07 249.11,416.06 249.37,419.62"/>
    </edge>
    <edge id=":14_9" function="internal">
        <lane id=":14_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.71" length="10.08" shape="246.18,419.40 245.98,416.92 245.01,414.82 243.27,413.11 240.75,411.79"/>
    </edge>
    <edge id=":14_10" function="internal">
        <lane id=":14_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="16.05" shape="246.18,419.40 246.63,415.51 247.40,411.48 248.39,407.48 249.50,403.73"/>
    </edge>
    <edge id=":14_11" function="internal">
        <lane id=":14_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.19" length="15.68" shape="246.18,419.40 247.07,415.89 249.18,413.14 252.51,411.15 257.07,409.93"/>
    </edge>
    <edge id=":15_0" function="internal">
        <lane id=":15_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="11.79" shape="248.10,502.64 244.91,502.05 242.27,501.84 239.63,501.98 236.41,502.43"/>
    </edge>
    <edge id=":15_1" function="internal">
        <lane id=":15_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.49" length="12.89" shape="248.10,502.64 244.97,501.50 242.67,499.59 241.21,496.90 240.60,493.45"/>
    </edge>
    <edge id=":15_2" function="internal">
        <lane id=":15_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.06" length="8.65" shape="243.79,493.29 244.20,495.63 245.17,497.45 246.69,498.74 248.77,499.51"/>
    </edge>
    <edge id=":15_3" function="internal">
        <lane id=":15_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.03" length="13.10" shape="243.79,493.29 243.48,496.81 242.15,499.51 239.79,501.38 236.41,502.43"/>
    </edge>
    <edge id=":15_4" function="internal">
        <lane id=":15_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.53" length="8.34" shape="235.90,499.27 238.05,498.60 239.55,497.41 240.40,495.70 240.60,493.45"/>
    </edge>
    <edge id=":15_5" function="internal">
        <lane id=":15_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="12.96" shape="235.90,499.27 239.30,498.82 242.35,498.70 245.39,498.92 248.77,499.51"/>
    </edge>
    <edge id=":16_0" function="internal">
        <lane id=":16_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.62" length="6.97" shape="410.41,55.15 408.68,55.78 407.38,56.79 406.50,58.18 406.06,59.97"/>
    </edge>
    <edge id=":16_1" function="internal">
        <lane id=":16_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.43" length="10.94" shape="410.41,55.15 407.33,55.72 404.98,55.72 402.74,55.06 399.97,53.62"/>
    </edge>
    <edge id=":16_2" function="internal">
        <lane id=":16_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="10.17" length="8.57" shape="401.56,50.84 403.77,52.02 405.47,52.54 407.24,52.51 409.71,52.03"/>
    </edge>
    <edge id=":16_3" function="internal">
        <lane id=":16_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.38" length="3.20" shape="401.56,50.84 403.79,52.54 404.02,52.86"/>
    </edge>
    <edge id=":16_6" function="internal">
        <lane id=":16_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.38" length="7.63" shape="404.02,52.86 405.29,54.62 406.04,57.10 406.06,59.97"/>
    </edge>
    <edge id=":16_4" function="internal">
        <lane id=":16_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.88" length="7.08" shape="402.88,59.60 402.87,57.71 402.39,56.08 401.42,54.72 399.97,53.62"/>
    </edge>
    <edge id=":16_5" function="internal">
        <lane id=":16_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.14" length="10.96" shape="402.88,59.60 403.58,56.79 404.95,54.60 407.00,53.01 409.71,52.03"/>
    </edge>
    <edge id=":17_0" function="internal">
        <lane id=":17_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.42" length="10.59" shape="415.27,162.67 412.68,163.22 410.73,164.58 409.41,166.74 408.73,169.70"/>
    </edge>
    <edge id=":17_1" function="internal">
        <lane id=":17_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.15" shape="415.27,162.67 411.50,162.92 407.71,163.27 403.94,163.70 400.20,164.21"/>
    </edge>
    <edge id=":17_2" function="internal">
        <lane id=":17_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.01" length="14.17" shape="415.27,162.67 411.40,162.32 408.57,160.82 406.77,158.17 406.00,154.37"/>
    </edge>
    <edge id=":17_3" function="internal">
        <lane id=":17_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.52" length="9.03" shape="409.19,154.19 409.68,156.61 410.83,158.30 412.64,159.25 415.10,159.48"/>
    </edge>
    <edge id=":17_4" function="internal">
        <lane id=":17_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.54" shape="409.19,154.19 409.32,158.02 409.27,161.95 409.07,165.88 408.73,169.70"/>
    </edge>
    <edge id=":17_5" function="internal">
        <lane id=":17_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.50" length="4.14" shape="409.19,154.19 408.82,158.05 408.69,158.28"/>
    </edge>
    <edge id=":17_12" function="internal">
        <lane id=":17_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.50" length="10.92" shape="408.69,158.28 407.19,161.01 404.32,163.06 400.20,164.21"/>
    </edge>
    <edge id=":17_6" function="internal">
        <lane id=":17_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.10" length="10.23" shape="399.73,161.04 402.60,160.26 404.60,158.89 405.73,156.93 406.00,154.37"/>
    </edge>
    <edge id=":17_7" function="internal">
        <lane id=":17_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.45" shape="399.73,161.04 403.52,160.53 407.40,160.08 411.29,159.73 415.10,159.48"/>
    </edge>
    <edge id=":17_8" function="internal">
        <lane id=":17_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.62" length="15.25" shape="399.73,161.04 404.08,161.03 407.03,162.47 408.58,165.36 408.73,169.70"/>
    </edge>
    <edge id=":17_9" function="internal">
        <lane id=":17_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.03" length="9.07" shape="405.55,169.36 405.46,166.78 404.54,165.06 402.78,164.20 400.20,164.21"/>
    </edge>
    <edge id=":17_10" function="internal">
        <lane id=":17_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.01" shape="405.55,169.36 405.89,165.62 406.08,161.87 406.12,158.12 406.00,154.37"/>
    </edge>
    <edge id=":17_11" function="internal">
        <lane id=":17_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.77" length="4.27" shape="405.55,169.36 406.53,165.20"/>
    </edge>
    <edge id=":17_13" function="internal">
        <lane id=":17_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.77" length="10.90" shape="406.53,165.20 408.45,162.17 411.30,160.26 415.10,159.48"/>
    </edge>
    <edge id=":18_0" function="internal">
        <lane id=":18_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.52" shape="394.15,284.29 393.24,298.79"/>
    </edge>
    <edge id=":18_1" function="internal">
        <lane id=":18_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.91" length="4.20" shape="394.15,284.29 393.39,288.19 393.26,288.38"/>
    </edge>
    <edge id=":18_6" function="internal">
        <lane id=":18_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.91" length="10.20" shape="393.26,288.38 391.55,290.85 388.65,292.25 384.68,292.41"/>
    </edge>
    <edge id=":18_2" function="internal">
        <lane id=":18_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.39" length="9.04" shape="385.01,289.22 387.50,289.13 389.32,288.24 390.47,286.58 390.95,284.13"/>
    </edge>
    <edge id=":18_3" function="internal">
        <lane id=":18_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.11" length="14.30" shape="385.01,289.22 388.86,290.17 391.51,292.08 392.97,294.95 393.24,298.79"/>
    </edge>
    <edge id=":18_4" function="internal">
        <lane id=":18_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.64" length="9.25" shape="390.05,298.55 389.87,296.09 388.92,294.24 387.19,293.02 384.68,292.41"/>
    </edge>
    <edge id=":18_5" function="internal">
        <lane id=":18_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.44" shape="390.05,298.55 390.95,284.13"/>
    </edge>
    <edge id=":19_0" function="internal">
        <lane id=":19_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.80" length="9.22" shape="384.86,403.98 384.05,401.57 382.70,399.92 380.80,399.03 378.36,398.90"/>
    </edge>
    <edge id=":19_1" function="internal">
        <lane id=":19_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.96" shape="384.86,403.98 384.32,400.13 384.10,396.05 384.16,391.97 384.48,388.08"/>
    </edge>
    <edge id=":19_2" function="internal">
        <lane id=":19_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.21" shape="384.86,403.98 384.76,400.12 384.89,399.81"/>
    </edge>
    <edge id=":19_12" function="internal">
        <lane id=":19_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.00" shape="384.89,399.81 386.08,397.05 388.84,394.79 393.03,393.34"/>
    </edge>
    <edge id=":19_3" function="internal">
        <lane id=":19_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.90" length="10.13" shape="393.70,396.47 390.81,397.44 388.90,398.92 387.97,400.90 388.00,403.38"/>
    </edge>
    <edge id=":19_4" function="internal">
        <lane id=":19_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.54" shape="393.70,396.47 389.94,397.23 386.07,397.91 382.17,398.48 378.36,398.90"/>
    </edge>
    <edge id=":19_5" function="internal">
        <lane id=":19_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.54" length="4.51" shape="393.70,396.47 389.20,396.79"/>
    </edge>
    <edge id=":19_13" function="internal">
        <lane id=":19_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.54" length="11.11" shape="389.20,396.79 386.17,395.49 384.59,392.59 384.48,388.08"/>
    </edge>
    <edge id=":19_6" function="internal">
        <lane id=":19_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="5.91" length="9.10" shape="387.66,388.45 387.73,391.08 388.64,392.77 390.41,393.52 393.03,393.34"/>
    </edge>
    <edge id=":19_7" function="internal">
        <lane id=":19_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="14.99" shape="387.66,388.45 387.34,392.19 387.26,395.94 387.47,399.68 388.00,403.38"/>
    </edge>
    <edge id=":19_8" function="internal">
        <lane id=":19_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.99" length="4.41" shape="387.66,388.45 386.65,392.74"/>
    </edge>
    <edge id=":19_14" function="internal">
        <lane id=":19_14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.99" length="10.89" shape="386.65,392.74 384.77,395.91 382.00,397.97 378.36,398.90"/>
    </edge>
    <edge id=":19_9" function="internal">
        <lane id=":19_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.67" length="10.89" shape="378.07,395.71 380.56,395.05 382.46,393.55 383.77,391.23 384.48,388.08"/>
    </edge>
    <edge id=":19_10" function="internal">
        <lane id=":19_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.16" shape="378.07,395.71 381.82,395.30 385.58,394.75 389.33,394.09 393.03,393.34"/>
    </edge>
    <edge id=":19_11" function="internal">
        <lane id=":19_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.25" length="3.74" shape="378.07,395.71 381.81,395.91"/>
    </edge>
    <edge id=":19_15" function="internal">
        <lane id=":19_15_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.25" length="10.28" shape="381.81,395.91 384.71,397.25 386.78,399.74 388.00,403.38"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.90" shape="17.80,149.03 17.43,145.31 17.17,141.61 17.00,137.90 16.92,134.16"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.11" length="4.10" shape="17.80,149.03 17.94,145.16 18.04,144.95"/>
    </edge>
    <edge id=":2_6" function="internal">
        <lane id=":2_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.11" length="10.39" shape="18.04,144.95 19.34,142.23 22.00,140.25 25.92,139.22"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.64" length="9.37" shape="26.31,142.39 23.75,143.06 22.00,144.33 21.08,146.20 20.98,148.67"/>
    </edge>
    <edge id=":2_3" function="internal">
        <lane id=":2_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.81" length="14.64" shape="26.31,142.39 22.24,142.31 19.31,140.91 17.54,138.19 16.92,134.16"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.27" length="9.04" shape="20.12,134.13 20.50,136.62 21.60,138.30 23.40,139.16 25.92,139.22"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.57" shape="20.12,134.13 20.20,137.81 20.36,141.41 20.62,145.01 20.98,148.67"/>
    </edge>
    <edge id=":20_0" function="internal">
        <lane id=":20_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="16.63" shape="378.12,527.13 374.12,527.45 369.80,527.56 365.50,527.37 361.55,526.80"/>
    </edge>
    <edge id=":20_1" function="internal">
        <lane id=":20_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.39" length="5.33" shape="378.12,527.13 372.97,527.02 372.82,526.93"/>
    </edge>
    <edge id=":20_6" function="internal">
        <lane id=":20_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.39" length="11.71" shape="372.82,526.93 370.07,525.31 369.43,522.00 371.03,517.11"/>
    </edge>
    <edge id=":20_2" function="internal">
        <lane id=":20_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="5.64" length="9.28" shape="373.92,518.49 373.04,521.16 373.39,522.96 374.97,523.89 377.78,523.95"/>
    </edge>
    <edge id=":20_3" function="internal">
        <lane id=":20_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="16.16" shape="373.92,518.49 371.36,522.73 368.44,525.53 365.17,526.89 361.55,526.80"/>
    </edge>
    <edge id=":20_4" function="internal">
        <lane id=":20_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.08" length="11.87" shape="362.21,523.67 364.69,523.67 366.99,522.58 369.10,520.39 371.03,517.11"/>
    </edge>
    <edge id=":20_5" function="internal">
        <lane id=":20_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.62" shape="362.21,523.67 366.01,524.23 369.96,524.40 373.94,524.28 377.78,523.95"/>
    </edge>
    <edge id=":21_0" function="internal">
        <lane id=":21_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="3.91" length="2.46" shape="498.01,41.25 497.77,40.62 497.39,40.21 496.87,40.00 496.20,40.01"/>
    </edge>
    <edge id=":21_1" function="internal">
        <lane id=":21_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.09" length="7.39" shape="495.71,36.85 497.71,36.82 499.29,37.43 500.43,38.67 501.13,40.55"/>
    </edge>
    <edge id=":22_0" function="internal">
        <lane id=":22_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.08" length="7.65" shape="522.08,146.52 522.06,148.61 521.39,150.21 520.05,151.31 518.05,151.92"/>
    </edge>
    <edge id=":22_1" function="internal">
        <lane id=":22_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="3.91" length="2.55" shape="517.56,148.75 518.23,148.55 518.68,148.18 518.90,147.65 518.91,146.96"/>
    </edge>
    <edge id=":24_0" function="internal">
        <lane id=":24_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.07" length="8.10" shape="496.83,392.77 498.95,393.48 500.29,394.70 500.85,396.42 500.62,398.65"/>
    </edge>
    <edge id=":24_1" function="internal">
        <lane id=":24_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="3.90" length="2.70" shape="497.52,397.87 497.59,397.13 497.41,396.56 496.96,396.15 496.25,395.91"/>
    </edge>
    <edge id=":3_0" function="internal">
        <lane id=":3_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.56" length="7.66" shape="40.27,278.95 38.23,279.04 36.57,279.70 35.30,280.96 34.42,282.80"/>
    </edge>
    <edge id=":3_1" function="internal">
        <lane id=":3_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.08" length="12.03" shape="40.27,278.95 37.14,278.23 34.78,276.71 33.19,274.40 32.36,271.29"/>
    </edge>
    <edge id=":3_2" function="internal">
        <lane id=":3_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.57" length="7.66" shape="35.54,270.89 36.06,272.87 37.08,274.34 38.58,275.30 40.57,275.77"/>
    </edge>
    <edge id=":3_3" function="internal">
        <lane id=":3_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="12.09" shape="35.54,270.89 35.85,274.18 35.79,276.92 35.33,279.63 34.42,282.80"/>
    </edge>
    <edge id=":3_4" function="internal">
        <lane id=":3_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.71" shape="31.37,281.81 32.27,278.86 32.68,276.63 32.69,274.36 32.36,271.29"/>
    </edge>
    <edge id=":3_5" function="internal">
        <lane id=":3_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.07" length="3.45" shape="31.37,281.81 32.76,278.92 32.93,278.75"/>
    </edge>
    <edge id=":3_6" function="internal">
        <lane id=":3_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.07" length="8.59" shape="32.93,278.75 34.76,276.95 37.36,275.90 40.57,275.77"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="12.95" length="18.37" shape="4.36,406.73 1.83,402.56 0.35,398.28 -0.08,393.88 0.53,389.37"/>
    </edge>
    <edge id=":4_1" function="internal">
        <lane id=":4_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.41" length="16.73" shape="4.36,406.73 1.93,402.34 1.93,398.99 4.36,396.67 9.20,395.40"/>
    </edge>
    <edge id=":4_2" function="internal">
        <lane id=":4_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="5.68" length="9.23" shape="9.60,398.57 6.93,399.28 5.59,400.55 5.59,402.40 6.93,404.82"/>
    </edge>
    <edge id=":4_3" function="internal">
        <lane id=":4_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.64" length="16.43" shape="9.60,398.57 4.64,398.55 1.48,397.00 0.11,393.95 0.53,389.37"/>
    </edge>
    <edge id=":4_4" function="internal">
        <lane id=":4_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.02" length="9.72" shape="3.63,390.14 3.41,392.77 4.27,394.53 6.20,395.40 9.20,395.40"/>
    </edge>
    <edge id=":4_5" function="internal">
        <lane id=":4_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.94" length="15.55" shape="3.63,390.14 3.13,393.93 3.51,397.65 4.77,401.28 6.93,404.82"/>
    </edge>
    <edge id=":6_0" function="internal">
        <lane id=":6_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.22" length="9.41" shape="167.14,19.76 165.88,17.45 164.24,15.91 162.23,15.16 159.84,15.17"/>
    </edge>
    <edge id=":6_1" function="internal">
        <lane id=":6_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.00" length="14.03" shape="167.14,19.76 166.24,16.03 166.74,12.89 168.63,10.34 171.93,8.38"/>
    </edge>
    <edge id=":6_2" function="internal">
        <lane id=":6_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.51" length="8.93" shape="173.16,11.34 171.06,12.58 169.86,14.21 169.54,16.20 170.11,18.58"/>
    </edge>
    <edge id=":6_3" function="internal">
        <lane id=":6_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="13.90" shape="173.16,11.34 169.83,12.64 166.62,13.68 163.36,14.52 159.84,15.17"/>
    </edge>
    <edge id=":6_4" function="internal">
        <lane id=":6_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="13.14" shape="159.34,12.01 162.74,11.39 165.76,10.63 168.71,9.65 171.93,8.38"/>
    </edge>
    <edge id=":6_5" function="internal">
        <lane id=":6_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.61" length="13.78" shape="159.34,12.01 162.89,11.97 165.87,13.05 168.28,15.25 170.11,18.58"/>
    </edge>
    <edge id=":7_0" function="internal">
        <lane id=":7_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.00" length="11.97" shape="180.66,123.64 177.42,124.34 175.00,125.81 173.39,128.03 172.59,131.01"/>
    </edge>
    <edge id=":7_1" function="internal">
        <lane id=":7_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="16.64" shape="180.66,123.64 164.12,125.39"/>
    </edge>
    <edge id=":7_2" function="internal">
        <lane id=":7_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.51" length="4.42" shape="180.66,123.64 176.24,123.41"/>
    </edge>
    <edge id=":7_12" function="internal">
        <lane id=":7_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.51" length="11.37" shape="176.24,123.41 176.07,123.41 173.22,121.73 172.09,118.62 172.69,114.07"/>
    </edge>
    <edge id=":7_3" function="internal">
        <lane id=":7_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="5.87" length="9.12" shape="175.78,114.93 175.43,117.56 176.08,119.35 177.73,120.32 180.37,120.45"/>
    </edge>
    <edge id=":7_4" function="internal">
        <lane id=":7_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="16.40" shape="175.78,114.93 174.79,118.78 173.90,122.91 173.14,127.08 172.59,131.01"/>
    </edge>
    <edge id=":7_5" function="internal">
        <lane id=":7_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="10.24" length="4.49" shape="175.78,114.93 174.07,119.09"/>
    </edge>
    <edge id=":7_13" function="internal">
        <lane id=":7_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="10.24" length="12.20" shape="174.07,119.09 171.56,122.22 168.24,124.32 164.12,125.39"/>
    </edge>
    <edge id=":7_6" function="internal">
        <lane id=":7_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.06" length="12.91" shape="163.72,122.21 166.89,121.38 169.44,119.75 171.37,117.31 172.69,114.07"/>
    </edge>
    <edge id=":7_7" function="internal">
        <lane id=":7_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="16.74" shape="163.72,122.21 180.37,120.45"/>
    </edge>
    <edge id=":7_8" function="internal">
        <lane id=":7_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.64" length="4.46" shape="163.72,122.21 168.04,122.30 168.16,122.37"/>
    </edge>
    <edge id=":7_14" function="internal">
        <lane id=":7_14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.64" length="10.72" shape="168.16,122.37 170.95,123.79 172.47,126.70 172.59,131.01"/>
    </edge>
    <edge id=":7_9" function="internal">
        <lane id=":7_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.06" length="9.07" shape="169.42,130.64 169.34,128.07 168.43,126.33 166.69,125.44 164.12,125.39"/>
    </edge>
    <edge id=":7_10" function="internal">
        <lane id=":7_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="16.90" shape="169.42,130.64 169.98,126.64 170.77,122.30 171.70,118.00 172.69,114.07"/>
    </edge>
    <edge id=":7_11" function="internal">
        <lane id=":7_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.27" length="4.61" shape="169.42,130.64 170.50,126.52 170.70,126.24"/>
    </edge>
    <edge id=":7_15" function="internal">
        <lane id=":7_15_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.27" length="11.79" shape="170.70,126.24 172.69,123.44 175.98,121.42 180.37,120.45"/>
    </edge>
    <edge id=":8_0" function="internal">
        <lane id=":8_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.77" length="11.03" shape="157.17,288.96 154.19,289.42 151.89,290.62 150.25,292.58 149.30,295.28"/>
    </edge>
    <edge id=":8_1" function="internal">
        <lane id=":8_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.64" shape="157.17,288.96 153.32,289.00 149.36,288.92 145.39,288.73 141.55,288.43"/>
    </edge>
    <edge id=":8_2" function="internal">
        <lane id=":8_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.69" length="15.01" shape="157.17,288.96 152.96,288.46 150.20,286.72 148.88,283.73 149.01,279.49"/>
    </edge>
    <edge id=":8_3" function="internal">
        <lane id=":8_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.12" length="9.06" shape="152.16,280.04 152.09,282.60 152.88,284.41 154.55,285.46 157.09,285.76"/>
    </edge>
    <edge id=":8_4" function="internal">
        <lane id=":8_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.50" shape="152.16,280.04 149.30,295.28"/>
    </edge>
    <edge id=":8_5" function="internal">
        <lane id=":8_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.49" length="4.48" shape="152.16,280.04 150.89,284.04 150.71,284.27"/>
    </edge>
    <edge id=":8_12" function="internal">
        <lane id=":8_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.49" length="10.69" shape="150.71,284.27 148.70,286.77 145.59,288.23 141.55,288.43"/>
    </edge>
    <edge id=":8_6" function="internal">
        <lane id=":8_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.10" length="10.29" shape="141.86,285.25 144.57,285.10 146.67,284.10 148.15,282.23 149.01,279.49"/>
    </edge>
    <edge id=":8_7" function="internal">
        <lane id=":8_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.25" shape="141.86,285.25 145.64,285.55 149.47,285.73 153.30,285.80 157.09,285.76"/>
    </edge>
    <edge id=":8_8" function="internal">
        <lane id=":8_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.83" length="14.60" shape="141.86,285.25 145.81,286.21 148.36,288.20 149.52,291.22 149.30,295.28"/>
    </edge>
    <edge id=":8_9" function="internal">
        <lane id=":8_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.29" length="9.04" shape="146.16,294.64 146.30,292.13 145.58,290.26 144.00,289.03 141.55,288.43"/>
    </edge>
    <edge id=":8_10" function="internal">
        <lane id=":8_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.42" shape="146.16,294.64 149.01,279.49"/>
    </edge>
    <edge id=":8_11" function="internal">
        <lane id=":8_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.08" length="4.03" shape="146.16,294.64 147.50,290.85"/>
    </edge>
    <edge id=":8_13" function="internal">
        <lane id=":8_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.08" length="11.36" shape="147.50,290.85 149.77,288.10 152.96,286.40 157.09,285.76"/>
    </edge>
    <edge id=":9_0" function="internal">
        <lane id=":9_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="11.21" shape="135.78,384.71 132.76,383.75 130.36,383.26 127.92,383.20 124.78,383.53"/>
    </edge>
    <edge id=":9_1" function="internal">
        <lane id=":9_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.03" length="3.48" shape="135.78,384.71 132.67,383.14"/>
    </edge>
    <edge id=":9_6" function="internal">
        <lane id=":9_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.03" length="9.43" shape="132.67,383.14 130.66,380.94 129.77,378.10 129.98,374.63"/>
    </edge>
    <edge id=":9_2" function="internal">
        <lane id=":9_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.53" length="8.22" shape="133.12,375.26 132.98,377.47 133.55,379.28 134.83,380.68 136.81,381.68"/>
    </edge>
    <edge id=":9_3" function="internal">
        <lane id=":9_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.70" length="12.61" shape="133.12,375.26 132.04,378.52 130.29,380.99 127.87,382.66 124.78,383.53"/>
    </edge>
    <edge id=":9_4" function="internal">
        <lane id=":9_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="7.30" length="8.63" shape="124.34,380.36 126.42,379.76 128.06,378.61 129.24,376.90 129.98,374.63"/>
    </edge>
    <edge id=":9_5" function="internal">
        <lane id=":9_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="12.67" shape="124.34,380.36 127.71,380.05 130.66,380.16 133.56,380.69 136.81,381.68"/>
    </edge>

    <edge id="-1000" from="6" to="1" priority="3" type="highway.residential" shape="166.01,12.58 55.40,29.97 15.42,39.27">
        <lane id="-1000_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="143.70" shape="159.84,15.17 55.70,31.54 18.41,40.22"/>
    </edge>
    <edge id="-1001" from="2" to="1" priority="11" type="highway.secondary" shape="18.59,141.73 18.05,83.61 15.42,39.27">
        <lane id="-1001_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="92.18" shape="16.92,134.16 16.45,83.66 13.98,42.06"/>
    </edge>
    <edge id="-1002" from="7" to="2" priority="10" type="highway.tertiary">
        <lane id="-1002_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="138.85" shape="164.12,125.39 26.31,142.39"/>
    </edge>
    <edge id="-1003" from="3" to="2" priority="10" type="highway.tertiary" shape="34.68,276.82 26.35,211.10 18.59,141.73">
        <lane id="-1003_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="123.13" shape="32.36,271.29 24.77,211.29 17.80,149.03"/>
    </edge>
    <edge id="-1004" from="8" to="3" priority="10" type="highway.tertiary" shape="149.22,287.56 97.57,282.59 67.88,279.97 34.68,276.82">
        <lane id="-1004_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="101.73" shape="141.55,288.43 97.43,284.19 67.73,281.56 40.27,278.95"/>
    </edge>
    <edge id="-1005" from="4" to="3" priority="11" type="highway.secondary" shape="0.00,398.16 2.53,387.95 5.08,377.74 7.68,367.54 10.35,357.37 13.10,347.22 15.95,337.09 18.88,326.99 21.91,316.92 25.02,306.87 28.20,296.84 31.43,286.83 34.68,276.82">
        <lane id="-1005_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="111.92" shape="0.53,389.37 0.98,387.56 3.53,377.35 6.14,367.14 8.81,356.96 11.56,346.79 14.41,336.65 17.35,326.54 20.38,316.45 23.50,306.39 26.68,296.36 29.90,286.33 31.37,281.81"/>
    </edge>
    <edge id="-1006" from="9" to="4" priority="3" type="highway.residential" shape="130.30,381.15 77.55,388.45 0.00,398.16">
        <lane id="-1006_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="116.16" shape="124.78,383.53 77.76,390.03 9.60,398.57"/>
    </edge>
    <edge id="-1007" from="5" to="4" priority="10" type="highway.tertiary" shape="34.58,477.43 25.32,463.58 9.13,410.48 0.00,398.16">
        <lane id="-1007_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="77.95" shape="33.25,478.32 23.86,464.28 7.68,411.21 4.36,406.73"/>
    </edge>
    <edge id="-1008" from="11" to="6" priority="11" type="highway.secondary" shape="261.81,15.39 251.30,10.27 240.78,5.74 230.23,2.29 219.63,0.31 208.99,0.00 198.30,1.36 187.56,4.18 176.79,8.09 166.01,12.58">
        <lane id="-1008_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="86.27" shape="255.74,14.21 250.64,11.73 240.22,7.24 229.83,3.84 219.46,1.91 209.07,1.60 198.60,2.93 188.04,5.71 177.37,9.58 173.16,11.34"/>
    </edge>
    <edge id="-1009" from="7" to="6" priority="10" type="highway.tertiary" shape="171.92,122.81 174.76,112.61 177.33,102.43 179.37,92.27 180.67,82.15 181.10,72.08 180.56,62.06 179.06,52.09 176.68,42.16 173.56,32.28 169.92,22.42 166.01,12.58">
        <lane id="-1009_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="96.77" shape="172.69,114.07 173.22,112.20 175.77,102.07 177.79,92.01 179.08,82.01 179.50,72.09 178.97,62.22 177.49,52.39 175.14,42.59 172.05,32.80 168.43,23.00 167.14,19.76"/>
    </edge>
    <edge id="-1010" from="12" to="7" priority="11" type="highway.secondary" shape="269.70,138.53 259.28,134.02 248.81,129.85 238.24,126.30 227.53,123.60 216.66,121.85 205.64,121.07 194.49,121.12 183.23,121.80 171.92,122.81">
        <lane id="-1010_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="79.31" shape="258.11,135.28 248.26,131.35 237.78,127.84 227.20,125.17 216.48,123.44 205.59,122.67 194.54,122.72 183.35,123.40 180.66,123.64"/>
    </edge>
    <edge id="-1011" from="8" to="7" priority="11" type="highway.secondary" shape="149.22,287.56 164.10,202.59 164.85,192.44 168.77,150.34 171.92,122.81">
        <lane id="-1011_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="150.36" shape="149.01,279.49 162.51,202.39 163.26,192.31 167.18,150.17 169.42,130.64"/>
    </edge>
    <edge id="-1012" from="13" to="8" priority="3" type="highway.residential" shape="284.89,272.25 274.55,274.34 264.21,276.36 253.86,278.29 243.50,280.07 233.11,281.67 222.70,283.07 212.26,284.25 201.80,285.21 191.32,285.96 180.82,286.53 170.29,286.96 159.76,287.29 149.22,287.56">
        <lane id="-1012_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="119.69" shape="275.93,275.69 274.87,275.91 264.52,277.94 254.15,279.87 243.76,281.65 233.34,283.26 222.90,284.66 212.43,285.84 201.93,286.80 191.42,287.56 180.89,288.13 170.35,288.56 159.81,288.89 157.17,288.96"/>
    </edge>
    <edge id="-1013" from="9" to="8" priority="11" type="highway.secondary">
        <lane id="-1013_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="81.60" shape="129.98,374.63 146.16,294.64"/>
    </edge>
    <edge id="-1014" from="14" to="9" priority="11" type="highway.secondary" shape="248.23,412.99 229.11,405.53 192.92,398.20 165.57,393.14 130.30,381.15">
        <lane id="-1014_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="108.71" shape="240.75,411.79 228.66,407.08 192.62,399.77 165.17,394.70 135.78,384.71"/>
    </edge>
    <edge id="-1015" from="15" to="10" priority="10" type="highway.tertiary" shape="242.53,499.82 222.68,503.03 168.55,499.55 149.26,504.44 127.15,501.82">
        <lane id="-1015_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="110.50" shape="236.41,502.43 222.76,504.64 168.70,501.17 149.36,506.07 126.96,503.41"/>
    </edge>
    <edge id="-1016" from="16" to="11" priority="11" type="highway.secondary" shape="405.06,54.70 395.56,49.25 386.02,43.94 376.41,38.88 366.69,34.20 356.85,29.98 346.86,26.29 336.71,23.19 326.39,20.68 315.92,18.75 305.30,17.35 294.55,16.42 283.69,15.86 272.77,15.56 261.81,15.39">
        <lane id="-1016_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="139.46" shape="399.97,53.62 394.77,50.64 385.26,45.34 375.69,40.31 366.03,35.65 356.26,31.46 346.35,27.81 336.28,24.73 326.06,22.24 315.67,20.33 305.12,18.94 294.44,18.02 283.63,17.46 272.73,17.16 267.58,17.08"/>
    </edge>
    <edge id="-1017" from="12" to="11" priority="3" type="highway.residential" shape="269.70,138.53 265.51,128.49 261.56,118.44 258.08,108.35 255.25,98.23 253.23,88.05 252.11,77.82 251.92,67.53 252.62,57.18 254.13,46.78 256.30,36.34 258.93,25.87 261.81,15.39">
        <lane id="-1017_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="110.19" shape="263.65,128.13 260.06,118.99 256.55,108.83 253.70,98.60 251.65,88.30 250.51,77.93 250.32,67.49 251.03,57.01 252.56,46.51 254.74,35.99 257.39,25.47 258.69,20.73"/>
    </edge>
    <edge id="-1018" from="17" to="12" priority="10" type="highway.tertiary" shape="408.01,161.45 396.80,163.09 385.63,164.53 374.52,165.59 363.50,166.10 352.60,165.93 341.82,164.99 331.18,163.23 320.68,160.64 310.31,157.29 300.05,153.25 289.88,148.66 279.77,143.69 269.70,138.53">
        <lane id="-1018_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="126.66" shape="400.20,164.21 397.02,164.67 385.81,166.12 374.63,167.19 363.53,167.70 352.52,167.53 341.62,166.58 330.86,164.79 320.24,162.18 309.77,158.79 299.42,154.72 289.19,150.11 279.05,145.12 277.84,144.50"/>
    </edge>
    <edge id="-1019" from="13" to="12" priority="10" type="highway.tertiary">
        <lane id="-1019_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="117.68" shape="282.51,265.54 269.23,148.62"/>
    </edge>
    <edge id="-1020" from="18" to="13" priority="10" type="highway.tertiary" shape="392.18,291.58 381.30,290.45 370.44,289.24 359.61,287.88 348.81,286.32 338.06,284.51 327.36,282.45 316.69,280.15 306.07,277.65 295.47,274.99 284.89,272.25">
        <lane id="-1020_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="95.02" shape="384.68,292.41 381.13,292.04 370.26,290.83 359.40,289.47 348.57,287.90 337.78,286.09 327.04,284.02 316.34,281.71 305.69,279.20 295.08,276.54 291.28,275.56"/>
    </edge>
    <edge id="-1021" from="14" to="13" priority="3" type="highway.residential" shape="248.23,412.99 270.31,343.57 267.94,324.61 268.91,321.79 284.89,272.25">
        <lane id="-1021_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="128.32" shape="249.50,403.73 268.68,343.42 266.30,324.44 267.39,321.28 280.46,280.77"/>
    </edge>
    <edge id="-1022" from="19" to="14" priority="11" type="highway.secondary" shape="385.09,396.68 300.97,404.39 248.23,412.99">
        <lane id="-1022_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="121.68" shape="378.36,398.90 301.17,405.98 257.58,413.09"/>
    </edge>
    <edge id="-1023" from="15" to="14" priority="11" type="highway.secondary" shape="242.53,499.82 241.58,481.45 243.76,476.91 248.23,412.99">
        <lane id="-1023_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="74.72" shape="240.60,493.45 239.96,481.13 242.18,476.49 246.18,419.40"/>
    </edge>
    <edge id="-1024" from="20" to="15" priority="3" type="highway.residential">
        <lane id="-1024_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="115.99" shape="361.55,526.80 248.10,502.64"/>
    </edge>
    <edge id="-1025" from="21" to="16" priority="11" type="highway.secondary" shape="498.92,37.97 436.51,47.73 405.06,54.70">
        <lane id="-1025_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="87.16" shape="496.20,40.01 436.81,49.30 410.41,55.15"/>
    </edge>
    <edge id="-1026" from="17" to="16" priority="11" type="highway.secondary" shape="408.01,161.45 403.75,88.35 402.18,79.32 405.06,54.70">
        <lane id="-1026_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="95.16" shape="406.00,154.37 402.16,88.53 400.56,79.36 402.88,59.60"/>
    </edge>
    <edge id="-1027" from="22" to="17" priority="3" type="highway.residential" shape="520.92,149.86 510.71,151.43 500.49,152.95 490.27,154.40 480.03,155.74 469.78,156.94 459.52,157.99 449.24,158.90 438.95,159.67 428.64,160.33 418.33,160.91 408.01,161.45">
        <lane id="-1027_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="103.41" shape="518.05,151.92 510.95,153.01 500.72,154.54 490.48,155.99 480.23,157.33 469.96,158.53 459.67,159.58 449.37,160.49 439.06,161.27 428.74,161.93 418.42,162.51 415.27,162.67"/>
    </edge>
    <edge id="-1028" from="18" to="17" priority="10" type="highway.tertiary" shape="392.18,291.58 393.79,259.59 395.54,256.33 398.17,252.91 408.01,161.45">
        <lane id="-1028_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="116.61" shape="390.95,284.13 392.21,259.16 394.19,255.45 396.63,252.29 405.55,169.36"/>
    </edge>
    <edge id="-1029" from="19" to="18" priority="10" type="highway.tertiary" shape="385.09,396.68 392.39,334.39 389.37,329.07 392.18,291.58">
        <lane id="-1029_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="90.78" shape="384.48,388.08 390.74,334.73 387.74,329.43 390.05,298.55"/>
    </edge>
    <edge id="-1030" from="24" to="19" priority="11" type="highway.secondary" shape="499.89,394.95 489.42,393.04 478.96,391.29 468.50,389.87 458.04,388.90 447.60,388.46 437.16,388.62 426.73,389.37 416.31,390.65 405.90,392.39 395.49,394.45 385.09,396.68">
        <lane id="-1030_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="103.46" shape="496.25,395.91 489.15,394.62 478.72,392.88 468.31,391.46 457.93,390.49 447.58,390.06 437.23,390.22 426.89,390.96 416.54,392.24 406.19,393.97 395.81,396.02 393.70,396.47"/>
    </edge>
    <edge id="-1031" from="20" to="19" priority="3" type="highway.residential" shape="368.25,526.59 372.85,517.02 377.25,507.43 381.28,497.79 384.77,488.08 387.61,478.28 389.70,468.39 391.00,458.40 391.50,448.31 391.25,438.11 390.34,427.84 388.90,417.49 387.09,407.10 385.09,396.68">
        <lane id="-1031_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="116.64" shape="371.03,517.11 371.40,516.34 375.78,506.79 379.78,497.21 383.25,487.58 386.06,477.90 388.12,468.13 389.40,458.26 389.90,448.29 389.65,438.20 388.75,428.02 387.32,417.74 385.52,407.38 384.86,403.98"/>
    </edge>
    <edge id="-1033" from="22" to="21" priority="10" type="highway.tertiary" shape="520.92,149.86 515.48,110.04 512.15,97.56 498.92,37.97">
        <lane id="-1033_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="107.86" shape="518.91,146.96 513.91,110.35 510.60,97.94 498.01,41.25"/>
    </edge>
    <edge id="1000" from="1" to="6" priority="3" type="highway.residential" shape="15.42,39.27 55.40,29.97 166.01,12.58">
        <lane id="1000_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="143.94" shape="17.69,37.10 55.09,28.40 159.34,12.01"/>
    </edge>
    <edge id="1001" from="1" to="2" priority="11" type="highway.secondary" shape="15.42,39.27 18.05,83.61 18.59,141.73">
        <lane id="1001_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="92.34" shape="17.18,41.87 19.64,83.55 20.12,134.13"/>
    </edge>
    <edge id="1002" from="2" to="7" priority="10" type="highway.tertiary">
        <lane id="1002_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="138.85" shape="25.92,139.22 163.72,122.21"/>
    </edge>
    <edge id="1003" from="2" to="3" priority="10" type="highway.tertiary" shape="18.59,141.73 26.35,211.10 34.68,276.82">
        <lane id="1003_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="123.09" shape="20.98,148.67 27.94,210.91 35.54,270.89"/>
    </edge>
    <edge id="1004" from="3" to="8" priority="10" type="highway.tertiary" shape="34.68,276.82 67.88,279.97 97.57,282.59 149.22,287.56">
        <lane id="1004_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="101.73" shape="40.57,275.77 68.02,278.37 97.72,281.00 141.86,285.25"/>
    </edge>
    <edge id="1005" from="3" to="4" priority="11" type="highway.secondary" shape="34.68,276.82 31.43,286.83 28.20,296.84 25.02,306.87 21.91,316.92 18.88,326.99 15.95,337.09 13.10,347.22 10.35,357.37 7.68,367.54 5.08,377.74 2.53,387.95 0.00,398.16">
        <lane id="1005_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="111.70" shape="34.42,282.80 32.95,287.32 29.72,297.33 26.55,307.35 23.44,317.39 20.42,327.45 17.48,337.53 14.65,347.64 11.90,357.78 9.23,367.95 6.63,378.13 4.08,388.33 3.63,390.14"/>
    </edge>
    <edge id="1006" from="4" to="9" priority="3" type="highway.residential" shape="0.00,398.16 77.55,388.45 130.30,381.15">
        <lane id="1006_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="116.12" shape="9.20,395.40 77.34,386.86 124.34,380.36"/>
    </edge>
    <edge id="1007" from="4" to="5" priority="10" type="highway.tertiary" shape="0.00,398.16 9.13,410.48 25.32,463.58 34.58,477.43">
        <lane id="1007_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="78.11" shape="6.93,404.82 10.58,409.75 26.78,462.89 35.91,476.54"/>
    </edge>
    <edge id="1008" from="6" to="11" priority="11" type="highway.secondary" shape="166.01,12.58 176.79,8.09 187.56,4.18 198.30,1.36 208.99,0.00 219.63,0.31 230.23,2.29 240.78,5.74 251.30,10.27 261.81,15.39">
        <lane id="1008_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="88.99" shape="171.93,8.38 176.21,6.60 187.08,2.65 197.99,-0.22 208.91,-1.60 219.81,-1.28 230.63,0.74 241.35,4.24 251.97,8.82 257.14,11.33"/>
    </edge>
    <edge id="1009" from="6" to="7" priority="10" type="highway.tertiary" shape="166.01,12.58 169.92,22.42 173.56,32.28 176.68,42.16 179.06,52.09 180.56,62.06 181.10,72.08 180.67,82.15 179.37,92.27 177.33,102.43 174.76,112.61 171.92,122.81">
        <lane id="1009_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="98.85" shape="170.11,18.58 171.41,21.85 175.08,31.76 178.22,41.74 180.63,51.78 182.15,61.90 182.70,72.07 182.27,82.29 180.95,92.53 178.89,102.78 176.31,113.02 175.78,114.93"/>
    </edge>
    <edge id="1010" from="7" to="12" priority="11" type="highway.secondary" shape="171.92,122.81 183.23,121.80 194.49,121.12 205.64,121.07 216.66,121.85 227.53,123.60 238.24,126.30 248.81,129.85 259.28,134.02 269.70,138.53">
        <lane id="1010_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="80.90" shape="180.37,120.45 183.11,120.21 194.44,119.52 205.70,119.47 216.85,120.26 227.85,122.03 238.69,124.77 249.36,128.35 259.38,132.34"/>
    </edge>
    <edge id="1011" from="7" to="8" priority="11" type="highway.secondary" shape="171.92,122.81 168.77,150.34 164.85,192.44 164.10,202.59 149.22,287.56">
        <lane id="1011_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="150.55" shape="172.59,131.01 170.36,150.50 166.45,192.58 165.69,202.79 152.16,280.04"/>
    </edge>
    <edge id="1012" from="8" to="13" priority="3" type="highway.residential" shape="149.22,287.56 159.76,287.29 170.29,286.96 180.82,286.53 191.32,285.96 201.80,285.21 212.26,284.25 222.70,283.07 233.11,281.67 243.50,280.07 253.86,278.29 264.21,276.36 274.55,274.34 284.89,272.25">
        <lane id="1012_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="119.13" shape="157.09,285.76 159.72,285.69 170.24,285.36 180.74,284.93 191.22,284.36 201.67,283.61 212.10,282.65 222.50,281.48 232.88,280.09 243.24,278.49 253.58,276.72 263.91,274.79 274.24,272.77 275.29,272.55"/>
    </edge>
    <edge id="1013" from="8" to="9" priority="11" type="highway.secondary">
        <lane id="1013_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="81.60" shape="149.30,295.28 133.12,375.26"/>
    </edge>
    <edge id="1014" from="9" to="14" priority="11" type="highway.secondary" shape="130.30,381.15 165.57,393.14 192.92,398.20 229.11,405.53 248.23,412.99">
        <lane id="1014_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="108.85" shape="136.81,381.68 165.98,391.59 193.22,396.63 229.56,403.99 241.91,408.81"/>
    </edge>
    <edge id="1015" from="10" to="15" priority="10" type="highway.tertiary" shape="127.15,501.82 149.26,504.44 168.55,499.55 222.68,503.03 242.53,499.82">
        <lane id="1015_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="109.60" shape="127.34,500.23 149.15,502.82 168.40,497.94 222.60,501.42 235.90,499.27"/>
    </edge>
    <edge id="1016" from="11" to="16" priority="11" type="highway.secondary" shape="261.81,15.39 272.77,15.56 283.69,15.86 294.55,16.42 305.30,17.35 315.92,18.75 326.39,20.68 336.71,23.19 346.86,26.29 356.85,29.98 366.69,34.20 376.41,38.88 386.02,43.94 395.56,49.25 405.06,54.70">
        <lane id="1016_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="141.07" shape="267.63,13.88 272.80,13.96 283.76,14.26 294.66,14.82 305.47,15.76 316.17,17.16 326.73,19.11 337.13,21.64 347.37,24.78 357.44,28.49 367.35,32.74 377.13,37.45 386.78,42.53 396.34,47.86 401.56,50.84"/>
    </edge>
    <edge id="1017" from="11" to="12" priority="3" type="highway.residential" shape="261.81,15.39 258.93,25.87 256.30,36.34 254.13,46.78 252.62,57.18 251.92,67.53 252.11,77.82 253.23,88.05 255.25,98.23 258.08,108.35 261.56,118.44 265.51,128.49 269.70,138.53">
        <lane id="1017_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="108.07" shape="261.77,21.57 260.48,26.28 257.86,36.70 255.71,47.06 254.21,57.35 253.52,67.57 253.71,77.72 254.81,87.81 256.81,97.86 259.61,107.88 263.06,117.88 266.60,126.89"/>
    </edge>
    <edge id="1018" from="12" to="17" priority="10" type="highway.tertiary" shape="269.70,138.53 279.77,143.69 289.88,148.66 300.05,153.25 310.31,157.29 320.68,160.64 331.18,163.23 341.82,164.99 352.60,165.93 363.50,166.10 374.52,165.59 385.63,164.53 396.80,163.09 408.01,161.45">
        <lane id="1018_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="124.68" shape="279.30,141.65 280.49,142.26 290.56,147.22 300.67,151.77 310.84,155.78 321.12,159.10 331.50,161.66 342.02,163.40 352.68,164.33 363.48,164.50 374.41,163.99 385.45,162.94 396.59,161.50 399.73,161.04"/>
    </edge>
    <edge id="1019" from="12" to="13" priority="10" type="highway.tertiary">
        <lane id="1019_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="117.68" shape="272.41,148.25 285.69,265.18"/>
    </edge>
    <edge id="1020" from="13" to="18" priority="10" type="highway.tertiary" shape="284.89,272.25 295.47,274.99 306.07,277.65 316.69,280.15 327.36,282.45 338.06,284.51 348.81,286.32 359.61,287.88 370.44,289.24 381.30,290.45 392.18,291.58">
        <lane id="1020_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="94.55" shape="292.08,272.46 295.87,273.44 306.45,276.09 317.05,278.59 327.68,280.89 338.35,282.94 349.06,284.74 359.82,286.30 370.63,287.65 381.48,288.86 385.01,289.22"/>
    </edge>
    <edge id="1021" from="13" to="14" priority="3" type="highway.residential" shape="284.89,272.25 268.91,321.79 267.94,324.61 270.31,343.57 248.23,412.99">
        <lane id="1021_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="128.30" shape="283.50,281.75 270.43,322.28 269.57,324.78 271.94,343.72 252.55,404.70"/>
    </edge>
    <edge id="1022" from="14" to="19" priority="11" type="highway.secondary" shape="248.23,412.99 300.97,404.39 385.09,396.68">
        <lane id="1022_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="121.90" shape="257.07,409.93 300.77,402.81 378.07,395.71"/>
    </edge>
    <edge id="1023" from="14" to="15" priority="11" type="highway.secondary" shape="248.23,412.99 243.76,476.91 241.58,481.45 242.53,499.82">
        <lane id="1023_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="74.31" shape="249.37,419.62 245.33,477.33 243.20,481.78 243.79,493.29"/>
    </edge>
    <edge id="1024" from="15" to="20" priority="3" type="highway.residential">
        <lane id="1024_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="115.99" shape="248.77,499.51 362.21,523.67"/>
    </edge>
    <edge id="1025" from="16" to="21" priority="11" type="highway.secondary" shape="405.06,54.70 436.51,47.73 498.92,37.97">
        <lane id="1025_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="87.36" shape="409.71,52.03 436.22,46.16 495.71,36.85"/>
    </edge>
    <edge id="1026" from="16" to="17" priority="11" type="highway.secondary" shape="405.06,54.70 402.18,79.32 403.75,88.35 408.01,161.45">
        <lane id="1026_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="94.60" shape="406.06,59.97 403.80,79.27 405.34,88.16 409.19,154.19"/>
    </edge>
    <edge id="1027" from="17" to="22" priority="3" type="highway.residential" shape="408.01,161.45 418.33,160.91 428.64,160.33 438.95,159.67 449.24,158.90 459.52,157.99 469.78,156.94 480.03,155.74 490.27,154.40 500.49,152.95 510.71,151.43 520.92,149.86">
        <lane id="1027_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="103.08" shape="415.10,159.48 418.24,159.31 428.55,158.73 438.84,158.07 449.11,157.30 459.37,156.40 469.61,155.35 479.84,154.15 490.05,152.82 500.26,151.37 510.47,149.84 517.56,148.75"/>
    </edge>
    <edge id="1028" from="17" to="18" priority="10" type="highway.tertiary" shape="408.01,161.45 398.17,252.91 395.54,256.33 393.79,259.59 392.18,291.58">
        <lane id="1028_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="116.45" shape="408.73,169.70 399.71,253.53 396.89,257.20 395.37,260.03 394.15,284.29"/>
    </edge>
    <edge id="1029" from="18" to="19" priority="10" type="highway.tertiary" shape="392.18,291.58 389.37,329.07 392.39,334.39 385.09,396.68">
        <lane id="1029_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="90.93" shape="393.24,298.79 391.01,328.70 394.04,334.06 387.66,388.45"/>
    </edge>
    <edge id="1030" from="19" to="24" priority="11" type="highway.secondary" shape="385.09,396.68 395.49,394.45 405.90,392.39 416.31,390.65 426.73,389.37 437.16,388.62 447.60,388.46 458.04,388.90 468.50,389.87 478.96,391.29 489.42,393.04 499.89,394.95">
        <lane id="1030_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="104.71" shape="393.03,393.34 395.17,392.88 405.61,390.82 416.08,389.07 426.58,387.77 437.09,387.02 447.62,386.86 458.15,387.30 468.68,388.28 479.20,389.71 489.70,391.46 496.83,392.77"/>
    </edge>
    <edge id="1031" from="19" to="20" priority="3" type="highway.residential" shape="385.09,396.68 387.09,407.10 388.90,417.49 390.34,427.84 391.25,438.11 391.50,448.31 391.00,458.40 389.70,468.39 387.61,478.28 384.77,488.08 381.28,497.79 377.25,507.43 372.85,517.02 368.25,526.59">
        <lane id="1031_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="118.68" shape="388.00,403.38 388.66,406.81 390.48,417.24 391.93,427.65 392.85,438.02 393.10,448.33 392.59,458.54 391.28,468.66 389.17,478.67 386.30,488.57 382.77,498.37 378.71,508.07 374.30,517.70 373.92,518.49"/>
    </edge>
    <edge id="1032" from="20" to="24" priority="10" type="highway.tertiary" shape="368.25,526.59 397.30,523.45 419.71,528.61 437.44,525.08 478.68,525.01 479.49,514.87 480.34,504.74 481.29,494.62 482.37,484.53 483.62,474.46 485.05,464.43 486.69,454.42 488.52,444.45 490.53,434.51 492.71,424.60 495.03,414.70 497.44,404.82 499.89,394.95">
        <lane id="1032_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="227.85" shape="377.78,523.95 397.40,521.83 419.74,526.97 437.28,523.48 477.20,523.41 477.89,514.74 478.75,504.60 479.70,494.46 480.78,484.35 482.03,474.25 483.47,464.19 485.11,454.15 486.94,444.15 488.97,434.18 491.15,424.24 493.47,414.33 495.88,404.44 497.52,397.87"/>
    </edge>
    <edge id="1033" from="21" to="22" priority="10" type="highway.tertiary" shape="498.92,37.97 512.15,97.56 515.48,110.04 520.92,149.86">
        <lane id="1033_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="108.13" shape="501.13,40.55 513.71,97.18 517.05,109.72 522.08,146.52"/>
    </edge>
    <edge id="1034" from="24" to="20" priority="10" type="highway.tertiary" shape="499.89,394.95 497.44,404.82 495.03,414.70 492.71,424.60 490.53,434.51 488.52,444.45 486.69,454.42 485.05,464.43 483.62,474.46 482.37,484.53 481.29,494.62 480.34,504.74 479.49,514.87 478.68,525.01 437.44,525.08 419.71,528.61 397.30,523.45 368.25,526.59">
        <lane id="1034_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="232.89" shape="500.62,398.65 498.99,405.21 496.59,415.07 494.27,424.95 492.10,434.84 490.09,444.76 488.26,454.70 486.63,464.67 485.21,474.68 483.96,484.71 482.88,494.78 481.94,504.88 481.08,515.00 480.16,526.60 437.60,526.68 419.69,530.25 397.21,525.07 378.12,527.13"/>
    </edge>

    <tlLogic id="12" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="19" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="24" type="static" programID="0" offset="0">
        <phase duration="42" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="42" state="GG"/>
        <phase duration="3"  state="yy"/>
    </tlLogic>
    <tlLogic id="3" type="static" programID="0" offset="0">
        <phase duration="42" state="rrGGGg"/>
        <phase duration="3"  state="rryyyy"/>
        <phase duration="42" state="GGGrrr"/>
        <phase duration="3"  state="yyyrrr"/>
    </tlLogic>
    <tlLogic id="7" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="9" type="static" programID="0" offset="0">
        <phase duration="42" state="GgrrGG"/>
        <phase duration="3"  state="yyrryy"/>
        <phase duration="42" state="rrGGGr"/>
        <phase duration="3"  state="rryyyr"/>
    </tlLogic>

    <junction id="1" type="priority" x="15.42" y="39.27" incLanes="-1001_0 -1000_0" intLanes=":1_0_0 :1_1_0" shape="12.39,42.15 18.77,41.77 17.32,35.54 14.44,36.82 13.46,37.81 12.79,39.02 12.43,40.47">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="10" type="dead_end" x="127.15" y="501.82" incLanes="-1015_0" intLanes="" shape="127.15,501.82 126.78,505.00 127.15,501.82"/>
    <junction id="11" type="priority" x="261.81" y="15.39" incLanes="-1016_0 1008_0 -1017_0" intLanes=":11_0_0 :11_1_0 :11_2_0 :11_6_0 :11_4_0 :11_5_0" shape="267.56,18.68 267.66,12.28 265.49,12.23 263.87,12.12 262.56,11.89 261.28,11.48 259.79,10.83 257.84,9.90 255.04,15.65 256.60,16.81 257.05,17.54 257.30,18.36 257.33,19.28 257.14,20.30 263.31,22.00 264.20,20.13 264.84,19.48 265.61,19.02 266.52,18.76">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="12" type="traffic_light" x="269.70" y="138.53" incLanes="-1019_0 -1018_0 1017_0 1010_0" intLanes=":12_0_0 :12_1_0 :12_12_0 :12_3_0 :12_4_0 :12_13_0 :12_6_0 :12_7_0 :12_14_0 :12_9_0 :12_10_0 :12_15_0" shape="267.64,148.80 274.00,148.07 274.15,146.07 274.55,145.55 275.18,145.35 276.04,145.48 277.11,145.93 280.03,140.23 276.54,138.34 274.05,136.65 272.25,134.89 270.85,132.76 269.56,129.99 268.08,126.28 262.17,128.74 262.55,130.55 262.33,131.04 261.83,131.26 261.06,131.20 260.01,130.87 257.47,136.75 260.32,138.10 262.70,139.72 264.63,141.59 266.09,143.73 267.10,146.13">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="111100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100011100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="13" type="priority" x="284.89" y="272.25" incLanes="-1020_0 1019_0 1012_0 -1021_0" intLanes=":13_0_0 :13_1_0 :13_2_0 :13_3_0 :13_4_0 :13_12_0 :13_6_0 :13_7_0 :13_8_0 :13_9_0 :13_10_0 :13_11_0" shape="290.88,277.11 292.48,270.91 289.83,269.72 288.85,268.83 288.10,267.75 287.58,266.47 287.28,265.00 280.92,265.72 280.46,268.07 279.66,269.03 278.48,269.83 276.92,270.48 274.98,270.99 276.24,277.26 278.28,277.24 278.88,277.62 279.18,278.25 279.20,279.14 278.94,280.28 285.03,282.24 286.56,278.94 287.48,277.89 288.51,277.23 289.64,276.97">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000100000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="000000000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000100010" foes="000000100010" cont="0"/>
        <request index="10" response="000111100110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="14" type="priority" x="248.23" y="412.99" incLanes="-1022_0 1021_0 1014_0 -1023_0" intLanes=":14_0_0 :14_1_0 :14_12_0 :14_3_0 :14_4_0 :14_5_0 :14_6_0 :14_7_0 :14_13_0 :14_9_0 :14_10_0 :14_11_0" shape="257.84,414.67 256.81,408.35 254.75,408.28 254.15,407.88 253.84,407.23 253.81,406.33 254.07,405.18 247.98,403.24 246.59,406.15 245.73,407.02 244.76,407.51 243.68,407.61 242.49,407.32 240.17,413.28 242.75,414.76 243.63,415.70 244.22,416.76 244.54,417.96 244.59,419.28 250.97,419.73 251.86,417.40 252.83,416.47 254.15,415.71 255.82,415.11">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000111000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="15" type="priority" x="242.53" y="499.82" incLanes="-1024_0 1023_0 1015_0" intLanes=":15_0_0 :15_1_0 :15_2_0 :15_3_0 :15_4_0 :15_5_0" shape="247.77,504.20 249.10,497.94 247.13,497.09 246.42,496.39 245.89,495.51 245.55,494.45 245.39,493.20 239.00,493.53 238.71,495.59 238.25,496.36 237.59,496.97 236.72,497.41 235.64,497.69 236.66,504.01 239.01,503.63 240.77,503.41 242.24,503.34 243.69,503.44 245.44,503.73">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="16" type="priority" x="405.06" y="54.70" incLanes="-1025_0 1016_0 -1026_0" intLanes=":16_0_0 :16_1_0 :16_2_0 :16_6_0 :16_4_0 :16_5_0" shape="410.75,56.71 409.37,50.47 406.69,50.94 405.72,50.91 404.77,50.67 403.70,50.20 402.35,49.46 399.17,55.01 400.50,56.13 400.93,56.82 401.21,57.59 401.33,58.46 401.29,59.41 407.64,60.15 408.14,58.52 408.59,57.88 409.17,57.37 409.89,56.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="17" type="priority" x="408.01" y="161.45" incLanes="-1027_0 1026_0 1018_0 -1028_0" intLanes=":17_0_0 :17_1_0 :17_2_0 :17_3_0 :17_4_0 :17_12_0 :17_6_0 :17_7_0 :17_8_0 :17_9_0 :17_10_0 :17_13_0" shape="415.35,164.27 415.02,157.88 412.77,157.55 411.96,157.04 411.36,156.29 410.97,155.31 410.79,154.09 404.40,154.47 403.96,156.90 403.30,157.83 402.33,158.57 401.07,159.11 399.50,159.46 400.43,165.79 402.58,165.91 403.29,166.35 403.76,167.04 403.98,167.99 403.96,169.19 410.32,169.87 411.14,166.86 411.87,165.79 412.81,165.00 413.97,164.49">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000111000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="18" type="priority" x="392.18" y="291.58" incLanes="1028_0 1020_0 -1029_0" intLanes=":18_0_0 :18_6_0 :18_2_0 :18_3_0 :18_4_0 :18_5_0" shape="395.75,284.37 389.36,284.05 388.80,286.22 388.21,286.94 387.41,287.42 386.40,287.65 385.18,287.63 384.51,294.00 386.84,294.69 387.62,295.33 388.15,296.16 388.43,297.20 388.46,298.43 394.84,298.91">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="19" type="traffic_light" x="385.09" y="396.68" incLanes="-1031_0 -1030_0 1029_0 1022_0" intLanes=":19_0_0 :19_1_0 :19_12_0 :19_3_0 :19_4_0 :19_13_0 :19_6_0 :19_7_0 :19_14_0 :19_9_0 :19_10_0 :19_15_0" shape="383.29,404.29 389.58,403.08 389.74,400.77 390.31,399.85 391.22,399.09 392.46,398.48 394.04,398.03 392.70,391.78 390.58,391.80 389.88,391.41 389.43,390.75 389.22,389.83 389.25,388.64 382.89,387.89 382.04,391.18 381.31,392.37 380.38,393.25 379.25,393.84 377.92,394.12 378.51,400.49 380.81,400.75 381.70,401.26 382.40,402.02 382.94,403.03">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="111100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100011100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="2" type="priority" x="18.59" y="141.73" incLanes="-1003_0 -1002_0 1001_0" intLanes=":2_0_0 :2_6_0 :2_2_0 :2_3_0 :2_4_0 :2_5_0" shape="16.21,149.21 22.57,148.50 22.81,146.23 23.33,145.38 24.12,144.72 25.18,144.25 26.51,143.98 25.73,137.63 23.52,137.45 22.74,136.99 22.18,136.28 21.84,135.33 21.72,134.12 15.32,134.18 15.35,137.38 15.40,139.76 15.48,141.71 15.62,143.66 15.86,146.02">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="20" type="priority" x="368.25" y="526.59" incLanes="1034_0 1031_0 1024_0" intLanes=":20_0_0 :20_6_0 :20_2_0 :20_3_0 :20_4_0 :20_5_0" shape="378.29,528.72 377.60,522.36 375.59,522.20 375.05,521.78 374.84,521.14 374.94,520.27 375.36,519.18 369.59,516.42 368.52,518.38 367.42,519.95 366.26,521.10 365.07,521.84 363.83,522.18 362.55,522.10 361.21,528.36 364.79,529.07 367.47,529.45 369.70,529.55 371.95,529.43 374.66,529.14">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="21" type="priority" x="498.92" y="37.97" incLanes="-1033_0 1025_0" intLanes=":21_0_0 :21_1_0" shape="496.45,41.59 502.70,40.21 501.31,37.05 500.24,36.04 498.90,35.41 497.31,35.15 495.46,35.27">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="22" type="priority" x="520.92" y="149.86" incLanes="1033_0 1027_0" intLanes=":22_0_0 :22_1_0" shape="523.66,146.31 517.32,147.17 518.29,153.50 521.65,152.27 522.74,151.22 523.44,149.88 523.75,148.24">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="24" type="traffic_light" x="499.89" y="394.95" incLanes="1030_0 1032_0" intLanes=":24_0_0 :24_1_0" shape="497.12,391.19 495.96,397.49 502.17,399.03 502.49,396.98 502.34,395.22 501.73,393.77 500.66,392.61 499.12,391.75">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="3" type="traffic_light" x="34.68" y="276.82" incLanes="-1004_0 1003_0 -1005_0" intLanes=":3_0_0 :3_1_0 :3_2_0 :3_3_0 :3_4_0 :3_6_0" shape="40.12,280.55 40.72,274.18 38.90,273.65 38.23,273.15 37.70,272.49 37.34,271.67 37.13,270.69 30.78,271.50 31.03,273.60 31.15,275.17 31.12,276.48 30.91,277.77 30.49,279.30 29.85,281.32 35.94,283.29 36.84,281.63 37.48,281.08 38.24,280.72 39.12,280.54">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="4" type="priority" x="0.00" y="398.16" incLanes="-1007_0 -1006_0 1005_0" intLanes=":4_0_0 :4_1_0 :4_2_0 :4_3_0 :4_4_0 :4_5_0" shape="3.07,407.68 8.21,403.87 7.33,402.03 7.42,401.33 7.86,400.79 8.65,400.40 9.80,400.16 9.01,393.81 6.46,393.71 5.66,393.29 5.18,392.61 5.03,391.69 5.19,390.52 -1.02,388.99 -1.59,392.25 -1.66,395.45 -1.22,398.59 -0.29,401.68 1.14,404.71">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="5" type="dead_end" x="34.58" y="477.43" incLanes="1007_0" intLanes="" shape="34.58,477.43 37.24,475.65 34.58,477.43"/>
    <junction id="6" type="priority" x="166.01" y="12.58" incLanes="-1009_0 -1008_0 1000_0" intLanes=":6_0_0 :6_1_0 :6_2_0 :6_3_0 :6_4_0 :6_5_0" shape="165.65,20.35 171.60,17.98 171.19,15.78 171.41,14.86 171.92,14.06 172.71,13.38 173.78,12.81 171.32,6.91 168.81,7.95 166.93,8.69 165.36,9.21 163.75,9.62 161.77,10.00 159.09,10.43 160.09,16.75 162.43,16.88 163.42,17.35 164.29,18.08 165.03,19.08">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="7" type="traffic_light" x="171.92" y="122.81" incLanes="-1010_0 1009_0 1002_0 -1011_0" intLanes=":7_0_0 :7_1_0 :7_12_0 :7_3_0 :7_4_0 :7_13_0 :7_6_0 :7_7_0 :7_14_0 :7_9_0 :7_10_0 :7_15_0" shape="180.80,125.23 180.23,118.86 178.14,118.63 177.51,118.16 177.17,117.46 177.10,116.53 177.32,115.36 171.15,113.64 170.46,115.58 169.53,117.20 168.38,118.52 166.99,119.53 165.37,120.23 163.53,120.63 164.31,126.98 166.47,127.15 167.17,127.60 167.64,128.31 167.85,129.26 167.83,130.46 174.18,131.19 175.20,128.12 176.15,126.99 177.40,126.13 178.95,125.55">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="8" type="priority" x="149.22" y="287.56" incLanes="-1012_0 1011_0 1004_0 -1013_0" intLanes=":8_0_0 :8_1_0 :8_2_0 :8_3_0 :8_4_0 :8_12_0 :8_6_0 :8_7_0 :8_8_0 :8_9_0 :8_10_0 :8_13_0" shape="157.22,290.55 157.05,284.16 154.90,283.78 154.22,283.25 153.80,282.50 153.64,281.52 153.74,280.32 147.44,279.22 146.45,281.88 145.65,282.76 144.65,283.36 143.43,283.65 142.01,283.65 141.40,290.02 143.53,290.67 144.19,291.29 144.59,292.11 144.72,293.12 144.59,294.33 150.86,295.60 152.01,292.86 152.95,291.88 154.13,291.18 155.55,290.73">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000111000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="9" type="traffic_light" x="130.30" y="381.15" incLanes="-1014_0 1013_0 1006_0" intLanes=":9_0_0 :9_6_0 :9_2_0 :9_3_0 :9_4_0 :9_5_0" shape="135.26,386.22 137.32,380.16 135.55,379.15 135.00,378.45 134.67,377.62 134.57,376.67 134.69,375.58 128.41,374.31 127.58,376.58 126.94,377.42 126.15,378.07 125.21,378.52 124.12,378.78 125.00,385.12 127.20,384.84 128.85,384.72 130.22,384.78 131.57,385.04 133.16,385.51">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>

    <junction id=":11_6_0" type="internal" x="260.00" y="13.32" incLanes=":11_3_0 -1016_0" intLanes=":11_0_0 :11_1_0 :11_5_0"/>
    <junction id=":12_12_0" type="internal" x="269.29" y="145.03" incLanes=":12_2_0 1017_0" intLanes=":12_4_0 :12_5_0 :12_6_0 :12_7_0 :12_10_0 :12_11_0"/>
    <junction id=":12_13_0" type="internal" x="274.64" y="142.11" incLanes=":12_5_0 1010_0" intLanes=":12_1_0 :12_2_0 :12_7_0 :12_8_0 :12_9_0 :12_10_0"/>
    <junction id=":12_14_0" type="internal" x="268.05" y="132.93" incLanes=":12_8_0 -1019_0" intLanes=":12_0_0 :12_1_0 :12_4_0 :12_5_0 :12_10_0 :12_11_0"/>
    <junction id=":12_15_0" type="internal" x="265.19" y="135.62" incLanes=":12_11_0 -1018_0" intLanes=":12_1_0 :12_2_0 :12_3_0 :12_4_0 :12_7_0 :12_8_0"/>
    <junction id=":13_12_0" type="internal" x="285.53" y="267.54" incLanes=":13_5_0 -1020_0" intLanes=":13_1_0 :13_2_0 :13_7_0 :13_8_0 :13_9_0 :13_10_0"/>
    <junction id=":14_12_0" type="internal" x="252.20" y="412.96" incLanes=":14_2_0 1014_0" intLanes=":14_4_0 :14_5_0 :14_6_0 :14_7_0 :14_10_0 :14_11_0"/>
    <junction id=":14_13_0" type="internal" x="244.78" y="410.34" incLanes=":14_8_0 -1022_0" intLanes=":14_0_0 :14_1_0 :14_4_0 :14_5_0 :14_10_0 :14_11_0"/>
    <junction id=":16_6_0" type="internal" x="404.02" y="52.86" incLanes=":16_3_0 -1025_0" intLanes=":16_0_0 :16_1_0 :16_5_0"/>
    <junction id=":17_12_0" type="internal" x="408.69" y="158.28" incLanes=":17_5_0 -1028_0" intLanes=":17_1_0 :17_2_0 :17_7_0 :17_8_0 :17_9_0 :17_10_0"/>
    <junction id=":17_13_0" type="internal" x="406.53" y="165.20" incLanes=":17_11_0 1026_0" intLanes=":17_1_0 :17_2_0 :17_3_0 :17_4_0 :17_7_0 :17_8_0"/>
    <junction id=":18_6_0" type="internal" x="393.26" y="288.38" incLanes=":18_1_0 -1029_0" intLanes=":18_3_0 :18_4_0 :18_5_0"/>
    <junction id=":19_12_0" type="internal" x="384.89" y="399.81" incLanes=":19_2_0 1029_0" intLanes=":19_4_0 :19_5_0 :19_6_0 :19_7_0 :19_10_0 :19_11_0"/>
    <junction id=":19_13_0" type="internal" x="389.20" y="396.79" incLanes=":19_5_0 1022_0" intLanes=":19_1_0 :19_2_0 :19_7_0 :19_8_0 :19_9_0 :19_10_0"/>
    <junction id=":19_14_0" type="internal" x="386.65" y="392.74" incLanes=":19_8_0 -1031_0" intLanes=":19_0_0 :19_1_0 :19_4_0 :19_5_0 :19_10_0 :19_11_0"/>
    <junction id=":19_15_0" type="internal" x="381.81" y="395.91" incLanes=":19_11_0 -1030_0" intLanes=":19_1_0 :19_2_0 :19_3_0 :19_4_0 :19_7_0 :19_8_0"/>
    <junction id=":2_6_0" type="internal" x="18.04" y="144.95" incLanes=":2_1_0 1001_0" intLanes=":2_3_0 :2_4_0 :2_5_0"/>
    <junction id=":20_6_0" type="internal" x="372.82" y="526.93" incLanes=":20_1_0 1024_0" intLanes=":20_3_0 :20_4_0 :20_5_0"/>
    <junction id=":3_6_0" type="internal" x="32.93" y="278.75" incLanes=":3_5_0 1003_0" intLanes=":3_1_0 :3_2_0 :3_3_0"/>
    <junction id=":7_12_0" type="internal" x="176.24" y="123.41" incLanes=":7_2_0 1002_0" intLanes=":7_4_0 :7_5_0 :7_6_0 :7_7_0 :7_10_0 :7_11_0"/>
    <junction id=":7_13_0" type="internal" x="174.07" y="119.09" incLanes=":7_5_0 -1011_0" intLanes=":7_1_0 :7_2_0 :7_7_0 :7_8_0 :7_9_0 :7_10_0"/>
    <junction id=":7_14_0" type="internal" x="168.16" y="122.37" incLanes=":7_8_0 -1010_0" intLanes=":7_0_0 :7_1_0 :7_4_0 :7_5_0 :7_10_0 :7_11_0"/>
    <junction id=":7_15_0" type="internal" x="170.70" y="126.24" incLanes=":7_11_0 1009_0" intLanes=":7_1_0 :7_2_0 :7_3_0 :7_4_0 :7_7_0 :7_8_0"/>
    <junction id=":8_12_0" type="internal" x="150.71" y="284.27" incLanes=":8_5_0 -1013_0" intLanes=":8_1_0 :8_2_0 :8_7_0 :8_8_0 :8_9_0 :8_10_0"/>
    <junction id=":8_13_0" type="internal" x="147.50" y="290.85" incLanes=":8_11_0 1011_0" intLanes=":8_1_0 :8_2_0 :8_3_0 :8_4_0 :8_7_0 :8_8_0"/>
    <junction id=":9_6_0" type="internal" x="132.67" y="383.14" incLanes=":9_1_0 1006_0" intLanes=":9_3_0 :9_4_0 :9_5_0"/>

    <connection from="-1000" to="1001" fromLane="0" toLane="0" via=":1_1_0" dir="r" state="M"/>
    <connection from="-1001" to="1000" fromLane="0" toLane="0" via=":1_0_0" dir="l" state="M"/>
    <connection from="-1002" to="1003" fromLane="0" toLane="0" via=":2_2_0" dir="r" state="m"/>
    <connection from="-1002" to="-1001" fromLane="0" toLane="0" via=":2_3_0" dir="l" state="m"/>
    <connection from="-1003" to="-1001" fromLane="0" toLane="0" via=":2_0_0" dir="s" state="M"/>
    <connection from="-1003" to="1002" fromLane="0" toLane="0" via=":2_1_0" dir="l" state="m"/>
    <connection from="-1004" to="1005" fromLane="0" toLane="0" via=":3_0_0" tl="3" linkIndex="0" dir="r" state="o"/>
    <connection from="-1004" to="-1003" fromLane="0" toLane="0" via=":3_1_0" tl="3" linkIndex="1" dir="l" state="o"/>
    <connection from="-1005" to="-1003" fromLane="0" toLane="0" via=":3_4_0" tl="3" linkIndex="4" dir="s" state="O"/>
    <connection from="-1005" to="1004" fromLane="0" toLane="0" via=":3_5_0" tl="3" linkIndex="5" dir="l" state="o"/>
    <connection from="-1006" to="1007" fromLane="0" toLane="0" via=":4_2_0" dir="r" state="m"/>
    <connection from="-1006" to="-1005" fromLane="0" toLane="0" via=":4_3_0" dir="l" state="m"/>
    <connection from="-1007" to="-1005" fromLane="0" toLane="0" via=":4_0_0" dir="L" state="M"/>
    <connection from="-1007" to="1006" fromLane="0" toLane="0" via=":4_1_0" dir="l" state="m"/>
    <connection from="-1008" to="1009" fromLane="0" toLane="0" via=":6_2_0" dir="r" state="M"/>
    <connection from="-1008" to="-1000" fromLane="0" toLane="0" via=":6_3_0" dir="s" state="M"/>
    <connection from="-1009" to="-1000" fromLane="0" toLane="0" via=":6_0_0" dir="r" state="m"/>
    <connection from="-1009" to="1008" fromLane="0" toLane="0" via=":6_1_0" dir="l" state="m"/>
    <connection from="-1010" to="1011" fromLane="0" toLane="0" via=":7_0_0" tl="7" linkIndex="0" dir="r" state="O"/>
    <connection from="-1010" to="-1002" fromLane="0" toLane="0" via=":7_1_0" tl="7" linkIndex="1" dir="s" state="O"/>
    <connection from="-1010" to="-1009" fromLane="0" toLane="0" via=":7_2_0" tl="7" linkIndex="2" dir="l" state="o"/>
    <connection from="-1011" to="-1002" fromLane="0" toLane="0" via=":7_9_0" tl="7" linkIndex="9" dir="r" state="o"/>
    <connection from="-1011" to="-1009" fromLane="0" toLane="0" via=":7_10_0" tl="7" linkIndex="10" dir="s" state="o"/>
    <connection from="-1011" to="1010" fromLane="0" toLane="0" via=":7_11_0" tl="7" linkIndex="11" dir="l" state="o"/>
    <connection from="-1012" to="1013" fromLane="0" toLane="0" via=":8_0_0" dir="r" state="m"/>
    <connection from="-1012" to="-1004" fromLane="0" toLane="0" via=":8_1_0" dir="s" state="m"/>
    <connection from="-1012" to="-1011" fromLane="0" toLane="0" via=":8_2_0" dir="l" state="m"/>
    <connection from="-1013" to="-1004" fromLane="0" toLane="0" via=":8_9_0" dir="r" state="M"/>
    <connection from="-1013" to="-1011" fromLane="0" toLane="0" via=":8_10_0" dir="s" state="M"/>
    <connection from="-1013" to="1012" fromLane="0" toLane="0" via=":8_11_0" dir="l" state="m"/>
    <connection from="-1014" to="-1006" fromLane="0" toLane="0" via=":9_0_0" tl="9" linkIndex="0" dir="s" state="O"/>
    <connection from="-1014" to="-1013" fromLane="0" toLane="0" via=":9_1_0" tl="9" linkIndex="1" dir="l" state="o"/>
    <connection from="-1016" to="1017" fromLane="0" toLane="0" via=":11_0_0" dir="r" state="M"/>
    <connection from="-1016" to="-1008" fromLane="0" toLane="0" via=":11_1_0" dir="s" state="M"/>
    <connection from="-1017" to="-1008" fromLane="0" toLane="0" via=":11_4_0" dir="r" state="m"/>
    <connection from="-1017" to="1016" fromLane="0" toLane="0" via=":11_5_0" dir="l" state="m"/>
    <connection from="-1018" to="1019" fromLane="0" toLane="0" via=":12_3_0" tl="12" linkIndex="3" dir="r" state="O"/>
    <connection from="-1018" to="-1010" fromLane="0" toLane="0" via=":12_4_0" tl="12" linkIndex="4" dir="s" state="O"/>
    <connection from="-1018" to="-1017" fromLane="0" toLane="0" via=":12_5_0" tl="12" linkIndex="5" dir="L" state="o"/>
    <connection from="-1019" to="-1010" fromLane="0" toLane="0" via=":12_0_0" tl="12" linkIndex="0" dir="r" state="o"/>
    <connection from="-1019" to="-1017" fromLane="0" toLane="0" via=":12_1_0" tl="12" linkIndex="1" dir="s" state="o"/>
    <connection from="-1019" to="1018" fromLane="0" toLane="0" via=":12_2_0" tl="12" linkIndex="2" dir="l" state="o"/>
    <connection from="-1020" to="1021" fromLane="0" toLane="0" via=":13_0_0" dir="r" state="M"/>
    <connection from="-1020" to="-1012" fromLane="0" toLane="0" via=":13_1_0" dir="s" state="M"/>
    <connection from="-1020" to="-1019" fromLane="0" toLane="0" via=":13_2_0" dir="l" state="m"/>
    <connection from="-1021" to="-1012" fromLane="0" toLane="0" via=":13_9_0" dir="r" state="m"/>
    <connection from="-1021" to="-1019" fromLane="0" toLane="0" via=":13_10_0" dir="s" state="m"/>
    <connection from="-1021" to="1020" fromLane="0" toLane="0" via=":13_11_0" dir="l" state="m"/>
    <connection from="-1022" to="1023" fromLane="0" toLane="0" via=":14_0_0" dir="r" state="M"/>
    <connection from="-1022" to="-1014" fromLane="0" toLane="0" via=":14_1_0" dir="s" state="M"/>
    <connection from="-1022" to="-1021" fromLane="0" toLane="0" via=":14_2_0" dir="l" state="m"/>
    <connection from="-1023" to="-1014" fromLane="0" toLane="0" via=":14_9_0" dir="r" state="m"/>
    <connection from="-1023" to="-1021" fromLane="0" toLane="0" via=":14_10_0" dir="s" state="m"/>
    <connection from="-1023" to="1022" fromLane="0" toLane="0" via=":14_11_0" dir="l" state="m"/>
    <connection from="-1024" to="-1015" fromLane="0" toLane="0" via=":15_0_0" dir="s" state="m"/>
    <connection from="-1024" to="-1023" fromLane="0" toLane="0" via=":15_1_0" dir="l" state="m"/>
    <connection from="-1025" to="1026" fromLane="0" toLane="0" via=":16_0_0" dir="r" state="M"/>
    <connection from="-1025" to="-1016" fromLane="0" toLane="0" via=":16_1_0" dir="s" state="M"/>
    <connection from="-1026" to="-1016" fromLane="0" toLane="0" via=":16_4_0" dir="r" state="m"/>
    <connection from="-1026" to="1025" fromLane="0" toLane="0" via=":16_5_0" dir="l" state="m"/>
    <connection from="-1027" to="1028" fromLane="0" toLane="0" via=":17_0_0" dir="r" state="m"/>
    <connection from="-1027" to="-1018" fromLane="0" toLane="0" via=":17_1_0" dir="s" state="m"/>
    <connection from="-1027" to="-1026" fromLane="0" toLane="0" via=":17_2_0" dir="l" state="m"/>
    <connection from="-1028" to="-1018" fromLane="0" toLane="0" via=":17_9_0" dir="r" state="M"/>
    <connection from="-1028" to="-1026" fromLane="0" toLane="0" via=":17_10_0" dir="s" state="M"/>
    <connection from="-1028" to="1027" fromLane="0" toLane="0" via=":17_11_0" dir="l" state="m"/>
    <connection from="-1029" to="-1020" fromLane="0" toLane="0" via=":18_4_0" dir="r" state="M"/>
    <connection from="-1029" to="-1028" fromLane="0" toLane="0" via=":18_5_0" dir="s" state="M"/>
    <connection from="-1030" to="1031" fromLane="0" toLane="0" via=":19_3_0" tl="19" linkIndex="3" dir="r" state="O"/>
    <connection from="-1030" to="-1022" fromLane="0" toLane="0" via=":19_4_0" tl="19" linkIndex="4" dir="s" state="O"/>
    <connection from="-1030" to="-1029" fromLane="0" toLane="0" via=":19_5_0" tl="19" linkIndex="5" dir="l" state="o"/>
    <connection from="-1031" to="-1022" fromLane="0" toLane="0" via=":19_0_0" tl="19" linkIndex="0" dir="r" state="o"/>
    <connection from="-1031" to="-1029" fromLane="0" toLane="0" via=":19_1_0" tl="19" linkIndex="1" dir="s" state="o"/>
    <connection from="-1031" to="1030" fromLane="0" toLane="0" via=":19_2_0" tl="19" linkIndex="2" dir="l" state="o"/>
    <connection from="-1033" to="-1025" fromLane="0" toLane="0" via=":21_0_0" dir="r" state="M"/>
    <connection from="1000" to="1008" fromLane="0" toLane="0" via=":6_4_0" dir="s" state="M"/>
    <connection from="1000" to="1009" fromLane="0" toLane="0" via=":6_5_0" dir="l" state="m"/>
    <connection from="1001" to="1002" fromLane="0" toLane="0" via=":2_4_0" dir="r" state="M"/>
    <connection from="1001" to="1003" fromLane="0" toLane="0" via=":2_5_0" dir="s" state="M"/>
    <connection from="1002" to="-1009" fromLane="0" toLane="0" via=":7_6_0" tl="7" linkIndex="6" dir="r" state="O"/>
    <connection from="1002" to="1010" fromLane="0" toLane="0" via=":7_7_0" tl="7" linkIndex="7" dir="s" state="O"/>
    <connection from="1002" to="1011" fromLane="0" toLane="0" via=":7_8_0" tl="7" linkIndex="8" dir="l" state="o"/>
    <connection from="1003" to="1004" fromLane="0" toLane="0" via=":3_2_0" tl="3" linkIndex="2" dir="r" state="O"/>
    <connection from="1003" to="1005" fromLane="0" toLane="0" via=":3_3_0" tl="3" linkIndex="3" dir="s" state="O"/>
    <connection from="1004" to="-1011" fromLane="0" toLane="0" via=":8_6_0" dir="r" state="m"/>
    <connection from="1004" to="1012" fromLane="0" toLane="0" via=":8_7_0" dir="s" state="m"/>
    <connection from="1004" to="1013" fromLane="0" toLane="0" via=":8_8_0" dir="l" state="m"/>
    <connection from="1005" to="1006" fromLane="0" toLane="0" via=":4_4_0" dir="r" state="M"/>
    <connection from="1005" to="1007" fromLane="0" toLane="0" via=":4_5_0" dir="R" state="M"/>
    <connection from="1006" to="-1013" fromLane="0" toLane="0" via=":9_4_0" tl="9" linkIndex="4" dir="r" state="O"/>
    <connection from="1006" to="1014" fromLane="0" toLane="0" via=":9_5_0" tl="9" linkIndex="5" dir="s" state="O"/>
    <connection from="1008" to="1016" fromLane="0" toLane="0" via=":11_2_0" dir="s" state="M"/>
    <connection from="1008" to="1017" fromLane="0" toLane="0" via=":11_3_0" dir="l" state="m"/>
    <connection from="1009" to="1010" fromLane="0" toLane="0" via=":7_3_0" tl="7" linkIndex="3" dir="r" state="o"/>
    <connection from="1009" to="1011" fromLane="0" toLane="0" via=":7_4_0" tl="7" linkIndex="4" dir="s" state="o"/>
    <connection from="1009" to="-1002" fromLane="0" toLane="0" via=":7_5_0" tl="7" linkIndex="5" dir="l" state="o"/>
    <connection from="1010" to="-1017" fromLane="0" toLane="0" via=":12_9_0" tl="12" linkIndex="9" dir="r" state="O"/>
    <connection from="1010" to="1018" fromLane="0" toLane="0" via=":12_10_0" tl="12" linkIndex="10" dir="s" state="O"/>
    <connection from="1010" to="1019" fromLane="0" toLane="0" via=":12_11_0" tl="12" linkIndex="11" dir="l" state="o"/>
    <connection from="1011" to="1012" fromLane="0" toLane="0" via=":8_3_0" dir="r" state="M"/>
    <connection from="1011" to="1013" fromLane="0" toLane="0" via=":8_4_0" dir="s" state="M"/>
    <connection from="1011" to="-1004" fromLane="0" toLane="0" via=":8_5_0" dir="l" state="m"/>
    <connection from="1012" to="-1019" fromLane="0" toLane="0" via=":13_6_0" dir="r" state="m"/>
    <connection from="1012" to="1020" fromLane="0" toLane="0" via=":13_7_0" dir="s" state="m"/>
    <connection from="1012" to="1021" fromLane="0" toLane="0" via=":13_8_0" dir="l" state="m"/>
    <connection from="1013" to="1014" fromLane="0" toLane="0" via=":9_2_0" tl="9" linkIndex="2" dir="r" state="o"/>
    <connection from="1013" to="-1006" fromLane="0" toLane="0" via=":9_3_0" tl="9" linkIndex="3" dir="l" state="o"/>
    <connection from="1014" to="-1021" fromLane="0" toLane="0" via=":14_6_0" dir="r" state="M"/>
    <connection from="1014" to="1022" fromLane="0" toLane="0" via=":14_7_0" dir="s" state="M"/>
    <connection from="1014" to="1023" fromLane="0" toLane="0" via=":14_8_0" dir="l" state="m"/>
    <connection from="1015" to="-1023" fromLane="0" toLane="0" via=":15_4_0" dir="r" state="M"/>
    <connection from="1015" to="1024" fromLane="0" toLane="0" via=":15_5_0" dir="s" state="m"/>
    <connection from="1016" to="1025" fromLane="0" toLane="0" via=":16_2_0" dir="s" state="M"/>
    <connection from="1016" to="1026" fromLane="0" toLane="0" via=":16_3_0" dir="l" state="m"/>
    <connection from="1017" to="1018" fromLane="0" toLane="0" via=":12_6_0" tl="12" linkIndex="6" dir="R" state="o"/>
    <connection from="1017" to="1019" fromLane="0" toLane="0" via=":12_7_0" tl="12" linkIndex="7" dir="s" state="o"/>
    <connection from="1017" to="-1010" fromLane="0" toLane="0" via=":12_8_0" tl="12" linkIndex="8" dir="l" state="o"/>
    <connection from="1018" to="-1026" fromLane="0" toLane="0" via=":17_6_0" dir="r" state="m"/>
    <connection from="1018" to="1027" fromLane="0" toLane="0" via=":17_7_0" dir="s" state="m"/>
    <connection from="1018" to="1028" fromLane="0" toLane="0" via=":17_8_0" dir="l" state="m"/>
    <connection from="1019" to="1020" fromLane="0" toLane="0" via=":13_3_0" dir="r" state="M"/>
    <connection from="1019" to="1021" fromLane="0" toLane="0" via=":13_4_0" dir="s" state="m"/>
    <connection from="1019" to="-1012" fromLane="0" toLane="0" via=":13_5_0" dir="l" state="m"/>
    <connection from="1020" to="-1028" fromLane="0" toLane="0" via=":18_2_0" dir="r" state="m"/>
    <connection from="1020" to="1029" fromLane="0" toLane="0" via=":18_3_0" dir="l" state="m"/>
    <connection from="1021" to="1022" fromLane="0" toLane="0" via=":14_3_0" dir="r" state="m"/>
    <connection from="1021" to="1023" fromLane="0" toLane="0" via=":14_4_0" dir="s" state="m"/>
    <connection from="1021" to="-1014" fromLane="0" toLane="0" via=":14_5_0" dir="l" state="m"/>
    <connection from="1022" to="-1029" fromLane="0" toLane="0" via=":19_9_0" tl="19" linkIndex="9" dir="r" state="O"/>
    <connection from="1022" to="1030" fromLane="0" toLane="0" via=":19_10_0" tl="19" linkIndex="10" dir="s" state="O"/>
    <connection from="1022" to="1031" fromLane="0" toLane="0" via=":19_11_0" tl="19" linkIndex="11" dir="l" state="o"/>
    <connection from="1023" to="1024" fromLane="0" toLane="0" via=":15_2_0" dir="r" state="M"/>
    <connection from="1023" to="-1015" fromLane="0" toLane="0" via=":15_3_0" dir="l" state="M"/>
    <connection from="1024" to="-1031" fromLane="0" toLane="0" via=":20_4_0" dir="r" state="M"/>
    <connection from="1024" to="1032" fromLane="0" toLane="0" via=":20_5_0" dir="s" state="M"/>
    <connection from="1025" to="1033" fromLane="0" toLane="0" via=":21_1_0" dir="l" state="M"/>
    <connection from="1026" to="1027" fromLane="0" toLane="0" via=":17_3_0" dir="r" state="M"/>
    <connection from="1026" to="1028" fromLane="0" toLane="0" via=":17_4_0" dir="s" state="M"/>
    <connection from="1026" to="-1018" fromLane="0" toLane="0" via=":17_5_0" dir="l" state="m"/>
    <connection from="1027" to="-1033" fromLane="0" toLane="0" via=":22_1_0" dir="r" state="M"/>
    <connection from="1028" to="1029" fromLane="0" toLane="0" via=":18_0_0" dir="s" state="M"/>
    <connection from="1028" to="-1020" fromLane="0" toLane="0" via=":18_1_0" dir="l" state="m"/>
    <connection from="1029" to="1030" fromLane="0" toLane="0" via=":19_6_0" tl="19" linkIndex="6" dir="r" state="o"/>
    <connection from="1029" to="1031" fromLane="0" toLane="0" via=":19_7_0" tl="19" linkIndex="7" dir="s" state="o"/>
    <connection from="1029" to="-1022" fromLane="0" toLane="0" via=":19_8_0" tl="19" linkIndex="8" dir="l" state="o"/>
    <connection from="1030" to="1034" fromLane="0" toLane="0" via=":24_0_0" tl="24" linkIndex="0" dir="l" state="O"/>
    <connection from="1031" to="1032" fromLane="0" toLane="0" via=":20_2_0" dir="r" state="m"/>
    <connection from="1031" to="-1024" fromLane="0" toLane="0" via=":20_3_0" dir="l" state="m"/>
    <connection from="1032" to="-1030" fromLane="0" toLane="0" via=":24_1_0" tl="24" linkIndex="1" dir="r" state="O"/>
    <connection from="1033" to="-1027" fromLane="0" toLane="0" via=":22_0_0" dir="l" state="M"/>
    <connection from="1034" to="-1024" fromLane="0" toLane="0" via=":20_0_0" dir="s" state="M"/>
    <connection from="1034" to="-1031" fromLane="0" toLane="0" via=":20_1_0" dir="l" state="m"/>

    <connection from=":1_0" to="1000" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_1" to="1001" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11_0" to="1017" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11_1" to="-1008" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_2" to="1016" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_3" to="1017" fromLane="0" toLane="0" via=":11_6_0" dir="l" state="m"/>
    <connection from=":11_6" to="1017" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":11_4" to="-1008" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11_5" to="1016" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":12_0" to="-1010" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12_1" to="-1017" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_2" to="1018" fromLane="0" toLane="0" via=":12_12_0" dir="l" state="m"/>
    <connection from=":12_12" to="1018" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":12_3" to="1019" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12_4" to="-1010" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_5" to="-1017" fromLane="0" toLane="0" via=":12_13_0" dir="L" state="m"/>
    <connection from=":12_13" to="-1017" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":12_6" to="1018" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":12_7" to="1019" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_8" to="-1010" fromLane="0" toLane="0" via=":12_14_0" dir="l" state="m"/>
    <connection from=":12_14" to="-1010" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":12_9" to="-1017" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12_10" to="1018" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_11" to="1019" fromLane="0" toLane="0" via=":12_15_0" dir="l" state="m"/>
    <connection from=":12_15" to="1019" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13_0" to="1021" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13_1" to="-1012" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_2" to="-1019" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13_3" to="1020" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13_4" to="1021" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_5" to="-1012" fromLane="0" toLane="0" via=":13_12_0" dir="l" state="m"/>
    <connection from=":13_12" to="-1012" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13_6" to="-1019" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13_7" to="1020" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_8" to="1021" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13_9" to="-1012" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13_10" to="-1019" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_11" to="1020" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":14_0" to="1023" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14_1" to="-1014" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_2" to="-1021" fromLane="0" toLane="0" via=":14_12_0" dir="l" state="m"/>
    <connection from=":14_12" to="-1021" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":14_3" to="1022" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14_4" to="1023" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_5" to="-1014" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":14_6" to="-1021" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14_7" to="1022" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_8" to="1023" fromLane="0" toLane="0" via=":14_13_0" dir="l" state="m"/>
    <connection from=":14_13" to="1023" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":14_9" to="-1014" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14_10" to="-1021" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_11" to="1022" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":15_0" to="-1015" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15_1" to="-1023" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":15_2" to="1024" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15_3" to="-1015" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":15_4" to="-1023" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15_5" to="1024" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_0" to="1026" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_1" to="-1016" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_2" to="1025" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_3" to="1026" fromLane="0" toLane="0" via=":16_6_0" dir="l" state="m"/>
    <connection from=":16_6" to="1026" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":16_4" to="-1016" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_5" to="1025" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":17_0" to="1028" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":17_1" to="-1018" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_2" to="-1026" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":17_3" to="1027" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":17_4" to="1028" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_5" to="-1018" fromLane="0" toLane="0" via=":17_12_0" dir="l" state="m"/>
    <connection from=":17_12" to="-1018" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":17_6" to="-1026" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":17_7" to="1027" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_8" to="1028" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":17_9" to="-1018" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":17_10" to="-1026" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_11" to="1027" fromLane="0" toLane="0" via=":17_13_0" dir="l" state="m"/>
    <connection from=":17_13" to="1027" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":18_0" to="1029" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":18_1" to="-1020" fromLane="0" toLane="0" via=":18_6_0" dir="l" state="m"/>
    <connection from=":18_6" to="-1020" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":18_2" to="-1028" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":18_3" to="1029" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":18_4" to="-1020" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":18_5" to="-1028" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_0" to="-1022" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_1" to="-1029" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_2" to="1030" fromLane="0" toLane="0" via=":19_12_0" dir="l" state="m"/>
    <connection from=":19_12" to="1030" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":19_3" to="1031" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_4" to="-1022" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_5" to="-1029" fromLane="0" toLane="0" via=":19_13_0" dir="l" state="m"/>
    <connection from=":19_13" to="-1029" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":19_6" to="1030" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_7" to="1031" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_8" to="-1022" fromLane="0" toLane="0" via=":19_14_0" dir="l" state="m"/>
    <connection from=":19_14" to="-1022" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":19_9" to="-1029" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_10" to="1030" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_11" to="1031" fromLane="0" toLane="0" via=":19_15_0" dir="l" state="m"/>
    <connection from=":19_15" to="1031" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_0" to="-1001" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_1" to="1002" fromLane="0" toLane="0" via=":2_6_0" dir="l" state="m"/>
    <connection from=":2_6" to="1002" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_2" to="1003" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_3" to="-1001" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_4" to="1002" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_5" to="1003" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20_0" to="-1024" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20_1" to="-1031" fromLane="0" toLane="0" via=":20_6_0" dir="l" state="m"/>
    <connection from=":20_6" to="-1031" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":20_2" to="1032" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":20_3" to="-1024" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":20_4" to="-1031" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":20_5" to="1032" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21_0" to="-1025" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21_1" to="1033" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":22_0" to="-1027" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":22_1" to="-1033" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":24_0" to="1034" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":24_1" to="-1030" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3_0" to="1005" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3_1" to="-1003" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3_2" to="1004" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3_3" to="1005" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_4" to="-1003" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_5" to="1004" fromLane="0" toLane="0" via=":3_6_0" dir="l" state="m"/>
    <connection from=":3_6" to="1004" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_0" to="-1005" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":4_1" to="1006" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_2" to="1007" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_3" to="-1005" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_4" to="1006" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_5" to="1007" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":6_0" to="-1000" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_1" to="1008" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6_2" to="1009" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_3" to="-1000" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_4" to="1008" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_5" to="1009" fromLane="0" toLane="0" dir="l" state="M"/>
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
    <connection from=":8_0" to="1013" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_1" to="-1004" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_2" to="-1011" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":8_3" to="1012" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_4" to="1013" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_5" to="-1004" fromLane="0" toLane="0" via=":8_12_0" dir="l" state="m"/>
    <connection from=":8_12" to="-1004" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":8_6" to="-1011" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_7" to="1012" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_8" to="1013" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":8_9" to="-1004" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_10" to="-1011" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_11" to="1012" fromLane="0" toLane="0" via=":8_13_0" dir="l" state="m"/>
    <connection from=":8_13" to="1012" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9_0" to="-1006" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_1" to="-1013" fromLane="0" toLane="0" via=":9_6_0" dir="l" state="m"/>
    <connection from=":9_6" to="-1013" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9_2" to="1014" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9_3" to="-1006" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9_4" to="-1013" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9_5" to="1014" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
