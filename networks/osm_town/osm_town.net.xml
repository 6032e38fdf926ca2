<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15 01:50:56 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <osm-files value="osm_town.osm"/>
    </input>

    <output>
        <output-file value="osm_town.net.xml"/>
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

    <location netOffset="-684592.61,-4927036.14" convBoundary="0.00,0.00,1604.27,1150.26" origBoundary="11.321177,44.472656,11.341344,44.483148" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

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

    <edge id=":1000#1-AddedOffRampNode_0" function="internal">
        <lane id=":1000#1-AddedOffRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="8.27" shape="599.64,763.89 602.15,763.82 603.86,763.00 605.56,762.18 608.08,762.12"/>
        <lane id=":1000#1-AddedOffRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="8.27" shape="599.64,763.89 607.52,765.27"/>
        <lane id=":1000#1-AddedOffRampNode_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="8.27" shape="599.09,767.04 606.97,768.42"/>
    </edge>
    <edge id=":1000#1-AddedOnRampNode_0" function="internal">
        <lane id=":1000#1-AddedOnRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="8.00" shape="397.83,736.61 405.80,737.32"/>
        <lane id=":1000#1-AddedOnRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="8.00" shape="397.57,739.80 405.54,740.50"/>
    </edge>
    <edge id=":1007-AddedOnRampNode_0" function="internal">
        <lane id=":1007-AddedOnRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="8.00" shape="606.51,784.40 598.63,783.03"/>
        <lane id=":1007-AddedOnRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="8.00" shape="607.07,781.25 599.18,779.88"/>
    </edge>
    <edge id=":117_0" function="internal">
        <lane id=":117_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.22" shape="702.79,801.95 699.63,801.36"/>
        <lane id=":117_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.22" shape="703.38,798.80 700.21,798.22"/>
    </edge>
    <edge id=":117_2" function="internal">
        <lane id=":117_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="20.83" length="3.22" shape="702.24,804.88 701.29,804.82 700.64,804.76 699.99,804.68 699.05,804.51"/>
    </edge>
    <edge id=":16_0" function="internal">
        <lane id=":16_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.12" shape="300.19,731.04 303.33,731.12"/>
        <lane id=":16_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.12" shape="300.12,734.23 303.22,734.32"/>
    </edge>
    <edge id=":16_2" function="internal">
        <lane id=":16_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="20.83" length="3.18" shape="300.26,727.96 303.44,727.93"/>
    </edge>
    <edge id=":173_0" function="internal">
        <lane id=":173_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.00" shape="1008.17,646.83 1007.94,654.82"/>
    </edge>
    <edge id=":173_1" function="internal">
        <lane id=":173_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.00" shape="1004.74,654.73 1004.97,646.73"/>
    </edge>
    <edge id=":173_2" function="internal">
        <lane id=":173_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="15.28" length="8.15" shape="1006.02,654.76 1006.03,652.38 1005.62,650.75 1005.15,649.13 1004.97,646.73"/>
    </edge>
    <edge id=":173_3" function="internal">
        <lane id=":173_3_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="3.12" length="2.71" shape="1006.02,654.76 1006.38,654.17 1007.04,653.99 1007.67,654.21 1007.94,654.82"/>
    </edge>
    <edge id=":188_0" function="internal">
        <lane id=":188_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.44" shape="999.65,944.97 999.36,955.40"/>
    </edge>
    <edge id=":188_1" function="internal">
        <lane id=":188_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="6.96" length="2.50" shape="999.65,944.97 999.05,947.39"/>
    </edge>
    <edge id=":188_4" function="internal">
        <lane id=":188_4_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="6.96" length="8.81" shape="999.05,947.39 997.40,948.97 994.71,949.69 990.97,949.55"/>
    </edge>
    <edge id=":188_2" function="internal">
        <lane id=":188_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="6.62" length="8.65" shape="996.16,955.31 995.89,953.05 994.93,951.34 993.29,950.17 990.97,949.55"/>
    </edge>
    <edge id=":188_3" function="internal">
        <lane id=":188_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.44" shape="996.16,955.31 996.46,944.87"/>
    </edge>
    <edge id=":199_0" function="internal">
        <lane id=":199_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.75" length="8.56" shape="1048.58,403.48 1046.27,403.79 1044.50,404.72 1043.28,406.26 1042.61,408.42"/>
    </edge>
    <edge id=":199_1" function="internal">
        <lane id=":199_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.52" length="8.40" shape="1042.97,395.25 1043.52,397.46 1044.63,399.03 1046.32,399.97 1048.57,400.28"/>
    </edge>
    <edge id=":199_2" function="internal">
        <lane id=":199_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="13.22" shape="1042.97,395.25 1043.24,398.71 1043.28,401.85 1043.07,404.98 1042.61,408.42"/>
    </edge>
    <edge id=":205_0" function="internal">
        <lane id=":205_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.53" length="8.20" shape="1019.22,430.34 1017.08,430.87 1015.52,431.95 1014.56,433.57 1014.20,435.75"/>
    </edge>
    <edge id=":205_1" function="internal">
        <lane id=":205_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="12.99" shape="1019.22,430.34 1015.80,430.61 1012.74,430.65 1009.69,430.44 1006.29,429.97"/>
    </edge>
    <edge id=":205_2" function="internal">
        <lane id=":205_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.53" length="8.20" shape="1011.00,435.66 1010.75,433.47 1009.89,431.79 1008.40,430.62 1006.29,429.97"/>
    </edge>
    <edge id=":211_0" function="internal">
        <lane id=":211_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="10.71" length="12.46" shape="984.21,406.97 983.56,404.61 982.07,402.25 979.76,399.89 976.62,397.54"/>
    </edge>
    <edge id=":211_1" function="internal">
        <lane id=":211_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="15.08" shape="984.21,406.97 983.82,403.19 983.61,399.37 983.88,395.63 984.93,392.08"/>
    </edge>
    <edge id=":211_2" function="internal">
        <lane id=":211_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="5.99" length="8.41" shape="978.39,394.87 980.32,395.71 982.06,395.52 983.59,394.31 984.93,392.08"/>
    </edge>
    <edge id=":217_0" function="internal">
        <lane id=":217_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.15" length="8.38" shape="1019.05,365.83 1018.43,367.78 1018.76,369.51 1020.04,371.03 1022.27,372.35"/>
    </edge>
    <edge id=":217_1" function="internal">
        <lane id=":217_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="9.72" length="11.75" shape="1007.70,371.76 1010.04,371.11 1012.24,369.66 1014.30,367.39 1016.22,364.33"/>
    </edge>
    <edge id=":217_2" function="internal">
        <lane id=":217_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.75" shape="1007.70,371.76 1011.43,371.35 1015.13,371.10 1018.76,371.32 1022.27,372.35"/>
    </edge>
    <edge id=":278_0" function="internal">
        <lane id=":278_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="7.56" length="3.96" shape="381.16,384.37 380.18,383.76 379.42,383.45 378.60,383.37 377.44,383.45"/>
    </edge>
    <edge id=":36_0" function="internal">
        <lane id=":36_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="20.83" length="3.84" shape="701.06,779.05 702.18,779.27 702.94,779.45 703.69,779.66 704.78,779.99"/>
    </edge>
    <edge id=":36_1" function="internal">
        <lane id=":36_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.34" shape="700.48,782.20 703.93,782.84"/>
        <lane id=":36_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.34" shape="699.89,785.34 703.01,785.92"/>
    </edge>

    <edge id="-1009" from="173" to="205" priority="11" type="highway.secondary" shape="1006.45,650.78 1007.03,630.80 1007.60,610.82 1008.17,590.84 1008.74,570.86 1009.31,550.88 1009.88,530.90 1010.45,510.92 1011.02,490.95 1011.59,470.97 1012.16,450.99 1012.73,431.01">
        <lane id="-1009_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="211.16" shape="1004.97,646.73 1005.43,630.75 1006.00,610.77 1006.57,590.80 1007.14,570.82 1007.71,550.84 1008.28,530.86 1008.85,510.88 1009.42,490.90 1009.99,470.92 1010.56,450.94 1011.00,435.66"/>
    </edge>
    <edge id="-1010" from="188" to="173" priority="11" type="highway.secondary" shape="997.90,950.46 998.47,930.49 999.04,910.51 999.61,890.53 1000.18,870.55 1000.75,850.57 1001.32,830.59 1001.89,810.61 1002.46,790.63 1003.03,770.65 1003.60,750.67 1004.17,730.69 1004.74,710.72 1005.31,690.74 1005.88,670.76 1006.45,650.78">
        <lane id="-1010_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="290.26" shape="996.46,944.87 996.87,930.44 997.44,910.46 998.01,890.48 998.58,870.50 999.15,850.52 999.72,830.54 1000.29,810.57 1000.86,790.59 1001.43,770.61 1002.00,750.63 1002.57,730.65 1003.14,710.67 1003.71,690.69 1004.28,670.71 1004.74,654.73"/>
    </edge>
    <edge id="-1011" from="198" to="188" priority="11" type="highway.secondary" shape="992.19,1150.26 992.76,1130.28 993.33,1110.30 993.90,1090.32 994.47,1070.34 995.04,1050.36 995.61,1030.38 996.19,1010.40 996.76,990.42 997.33,970.44 997.90,950.46">
        <lane id="-1011_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="194.98" shape="990.59,1150.21 991.16,1130.23 991.73,1110.25 992.30,1090.27 992.87,1070.29 993.45,1050.31 994.02,1030.34 994.59,1010.36 995.16,990.38 995.73,970.40 996.16,955.31"/>
    </edge>
    <edge id="-1014" from="278" to="211" priority="10" type="highway.tertiary" shape="382.05,383.04 401.74,396.07 421.45,408.56 441.19,419.98 460.97,429.86 480.81,437.80 500.72,443.47 520.69,446.64 540.74,447.21 560.86,445.18 581.06,440.65 601.31,433.86 621.63,425.12 641.99,414.84 662.38,403.49 682.78,391.60 703.18,379.71 723.57,368.37 743.93,358.09 764.24,349.35 784.50,342.55 804.70,338.03 824.82,335.99 844.87,336.57 864.85,339.74 884.75,345.41 904.59,353.35 924.37,363.23 944.11,374.66 963.82,387.15 983.51,400.18">
        <lane id="-1014_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="649.54" shape="382.93,381.70 402.61,394.73 422.28,407.19 441.95,418.57 461.63,428.40 481.33,436.28 501.06,441.90 520.84,445.04 540.68,445.61 560.61,443.60 580.63,439.11 600.74,432.36 620.95,423.67 641.24,413.42 661.58,402.10 681.97,390.22 702.39,378.32 722.82,366.95 743.25,356.64 763.67,347.85 784.07,341.01 804.44,336.45 824.76,334.39 845.02,334.97 865.19,338.18 885.27,343.90 905.24,351.89 925.13,361.82 944.94,373.29 964.69,385.80 978.39,394.87"/>
    </edge>
    <edge id="-1016" from="318" to="199" priority="10" type="highway.tertiary" shape="1556.80,0.00 1535.82,32.06 1514.87,62.79 1493.96,92.18 1473.09,120.24 1452.26,146.97 1431.47,172.37 1410.71,196.44 1390.00,219.18 1369.32,240.58 1348.68,260.65 1328.08,279.39 1307.51,296.80 1286.99,312.87 1266.50,327.62 1246.05,341.03 1225.64,353.11 1205.27,363.86 1184.93,373.27 1164.64,381.36 1144.38,388.11 1124.16,393.53 1103.98,397.62 1083.83,400.38 1063.73,401.80 1043.66,401.90">
        <lane id="-1016_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="676.02" shape="1558.14,0.88 1537.15,32.95 1516.18,63.70 1495.26,93.12 1474.37,121.21 1453.51,147.97 1432.69,173.40 1411.91,197.50 1391.16,220.27 1370.45,241.71 1349.78,261.82 1329.13,280.59 1308.52,298.04 1287.95,314.15 1267.41,328.94 1246.90,342.39 1226.42,354.51 1205.98,365.29 1185.57,374.75 1165.19,382.86 1144.84,389.65 1124.53,395.09 1104.24,399.20 1084.00,401.97 1063.79,403.40 1048.58,403.48"/>
    </edge>
    <edge id="-1017" from="333" to="217" priority="10" type="highway.tertiary" shape="1000.08,70.73 1008.36,90.96 1017.52,111.22 1026.95,131.48 1036.02,151.74 1044.14,171.96 1050.78,192.15 1055.47,212.28 1057.89,232.34 1057.86,252.34 1055.35,272.26 1050.46,292.12 1043.49,311.91 1034.81,331.66 1024.93,351.37 1014.44,371.07">
        <lane id="-1017_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="314.63" shape="1001.56,70.12 1009.83,90.33 1018.97,110.55 1028.40,130.82 1037.49,151.11 1045.65,171.42 1052.32,191.72 1057.05,212.00 1059.49,232.25 1059.46,252.44 1056.92,272.55 1052.00,292.58 1044.97,312.50 1036.26,332.34 1026.35,352.11 1019.05,365.83"/>
    </edge>
    <edge id="1000#0" from="1" to="16" priority="14" type="highway.motorway" spreadType="center" shape="0.45,748.79 20.58,746.51 40.71,744.34 60.83,742.31 80.95,740.41 101.06,738.68 121.17,737.12 141.27,735.74 161.37,734.57 181.46,733.61 201.55,732.86 221.63,732.35 241.70,732.07 261.76,732.03 281.82,732.23 301.87,732.67">
        <lane id="1000#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="300.41" shape="0.27,747.20 20.41,744.92 40.54,742.75 60.67,740.71 80.80,738.82 100.93,737.08 121.05,735.52 141.17,734.15 161.28,732.97 181.39,732.01 201.50,731.26 221.59,730.75 241.68,730.47 261.77,730.43 281.85,730.63 300.19,731.04"/>
        <lane id="1000#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="300.41" shape="0.63,750.38 20.76,748.10 40.87,745.94 60.99,743.90 81.09,742.00 101.19,740.27 121.29,738.71 141.37,737.34 161.45,736.17 181.53,735.21 201.60,734.46 221.66,733.95 241.71,733.67 261.76,733.63 281.80,733.83 300.12,734.23"/>
    </edge>
    <edge id="1000#1" from="1000#1-AddedOnRampNode" to="1000#1-AddedOffRampNode" priority="14" type="highway.motorway" spreadType="center" shape="401.69,738.54 402.02,738.57 422.03,740.45 442.04,742.56 462.04,744.87 482.03,747.38 502.02,750.08 522.00,752.96 541.98,755.99 561.95,759.17 581.92,762.48 601.89,765.90 603.30,766.15">
        <lane id="1000#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="195.56" shape="405.80,737.32 422.19,738.86 442.21,740.97 462.23,743.28 482.24,745.79 502.24,748.50 522.23,751.37 542.22,754.41 562.21,757.59 582.19,760.90 599.64,763.89"/>
        <lane id="1000#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="195.56" shape="405.54,740.50 421.88,742.04 441.86,744.15 461.85,746.46 481.82,748.97 501.80,751.67 521.76,754.54 541.73,757.57 561.69,760.75 581.65,764.06 599.09,767.04"/>
    </edge>
    <edge id="1000#1-AddedOffRampEdge" from="1000#1-AddedOffRampNode" to="36" priority="14" type="highway.motorway" spreadType="center" shape="603.58,764.58 622.13,767.84 642.10,771.43 662.06,775.08 682.02,778.77 701.98,782.48">
        <lane id="1000#1-AddedOffRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="94.48" shape="608.08,762.12 622.69,764.69 642.67,768.28 662.64,771.93 682.60,775.62 701.06,779.05"/>
        <lane id="1000#1-AddedOffRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="94.48" shape="607.52,765.27 622.13,767.84 642.10,771.43 662.06,775.08 682.02,778.77 700.48,782.20"/>
        <lane id="1000#1-AddedOffRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="94.48" shape="606.97,768.42 621.57,770.99 641.53,774.58 661.48,778.23 681.44,781.92 699.89,785.34"/>
    </edge>
    <edge id="1000#1-AddedOnRampEdge" from="16" to="1000#1-AddedOnRampNode" priority="14" type="highway.motorway" spreadType="center" shape="301.93,731.07 321.98,731.77 342.04,732.71 362.09,733.89 382.13,735.31 401.82,736.94">
        <lane id="1000#1-AddedOnRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="94.67" acceleration="1" shape="303.44,727.93 322.11,728.57 342.21,729.51 362.30,730.70 382.38,732.12 398.10,733.43"/>
        <lane id="1000#1-AddedOnRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="94.67" shape="303.33,731.12 321.98,731.77 342.04,732.71 362.09,733.89 382.13,735.31 397.83,736.61"/>
        <lane id="1000#1-AddedOnRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="94.67" shape="303.22,734.32 321.85,734.97 341.87,735.90 361.88,737.09 381.88,738.51 397.57,739.80"/>
    </edge>
    <edge id="1001" from="36" to="81" priority="14" type="highway.motorway" spreadType="center" shape="701.69,784.05 721.65,787.76 741.61,791.44 761.57,795.09 781.53,798.68 801.49,802.20 821.46,805.62 841.43,808.93 861.40,812.11 881.38,815.15 901.36,818.02 921.35,820.72 941.34,823.24 961.34,825.55 981.34,827.66 1001.35,829.55 1021.37,831.21 1041.39,832.63 1061.42,833.81 1081.46,834.75 1101.50,835.45 1121.55,835.90 1141.61,836.10 1161.68,836.07 1181.75,835.79 1201.83,835.27 1221.91,834.53 1242.00,833.57 1262.10,832.40 1282.20,831.03 1302.31,829.48 1322.42,827.75 1342.54,825.86 1362.67,823.82 1382.79,821.66 1402.92,819.38 1423.05,817.01 1443.19,814.57 1463.32,812.06 1483.46,809.52 1503.60,806.96 1523.73,804.40 1543.87,801.86 1564.01,799.36 1584.14,796.91 1604.27,794.54">
        <lane id="1001_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="906.75" shape="703.93,782.84 721.94,786.18 741.90,789.87 761.85,793.52 781.81,797.11 801.76,800.62 821.72,804.04 841.68,807.35 861.65,810.53 881.61,813.56 901.58,816.44 921.55,819.14 941.53,821.65 961.51,823.96 981.50,826.07 1001.49,827.95 1021.49,829.61 1041.49,831.03 1061.50,832.22 1081.52,833.16 1101.55,833.85 1121.58,834.30 1141.62,834.50 1161.66,834.47 1181.72,834.19 1201.78,833.67 1221.84,832.93 1241.92,831.98 1262.00,830.81 1282.09,829.44 1302.18,827.88 1322.28,826.15 1342.39,824.27 1362.50,822.23 1382.62,820.07 1402.74,817.79 1422.86,815.42 1442.99,812.98 1463.12,810.48 1483.26,807.93 1503.39,805.37 1523.53,802.81 1543.67,800.27 1563.81,797.77 1583.95,795.32 1604.09,792.95"/>
        <lane id="1001_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="906.75" shape="703.01,785.92 721.36,789.33 741.32,793.02 761.28,796.67 781.25,800.26 801.22,803.78 821.19,807.20 841.17,810.51 861.15,813.69 881.14,816.73 901.14,819.61 921.14,822.31 941.15,824.83 961.16,827.14 981.18,829.25 1001.21,831.14 1021.24,832.80 1041.29,834.23 1061.34,835.41 1081.39,836.35 1101.45,837.05 1121.53,837.50 1141.60,837.70 1161.69,837.67 1181.78,837.39 1201.88,836.87 1221.98,836.13 1242.09,835.17 1262.20,834.00 1282.32,832.63 1302.44,831.07 1322.57,829.34 1342.70,827.45 1362.83,825.41 1382.97,823.25 1403.10,820.97 1423.24,818.60 1443.38,816.15 1463.52,813.65 1483.66,811.11 1503.80,808.55 1523.94,805.99 1544.07,803.45 1564.20,800.94 1584.33,798.50 1604.46,796.13"/>
    </edge>
    <edge id="1004" from="162" to="117" priority="14" type="highway.motorway" spreadType="center" shape="1603.81,810.52 1583.68,812.89 1563.55,815.34 1543.41,817.84 1523.28,820.38 1503.14,822.94 1483.00,825.51 1462.86,828.05 1442.73,830.55 1422.59,833.00 1402.46,835.37 1382.33,837.64 1362.21,839.81 1342.09,841.84 1321.97,843.73 1301.85,845.46 1281.75,847.02 1261.64,848.39 1241.55,849.56 1221.45,850.52 1201.37,851.26 1181.29,851.77 1161.22,852.05 1141.15,852.09 1121.10,851.88 1101.04,851.43 1081.00,850.74 1060.96,849.80 1040.93,848.61 1020.91,847.19 1000.89,845.53 980.88,843.64 960.88,841.54 940.88,839.22 920.89,836.71 900.90,834.01 880.92,831.13 860.94,828.09 840.97,824.91 821.00,821.60 801.03,818.18 781.07,814.67 761.11,811.08 741.15,807.43 721.19,803.74 701.23,800.03">
        <lane id="1004_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="906.68" shape="1604.00,812.11 1583.87,814.48 1563.74,816.93 1543.61,819.43 1523.48,821.97 1503.34,824.53 1483.20,827.09 1463.06,829.63 1442.92,832.14 1422.78,834.59 1402.65,836.96 1382.51,839.23 1362.37,841.40 1342.24,843.43 1322.11,845.32 1301.98,847.06 1281.86,848.61 1261.74,849.98 1241.63,851.15 1221.52,852.12 1201.42,852.86 1181.32,853.37 1161.23,853.65 1141.15,853.69 1121.07,853.48 1101.00,853.03 1080.94,852.34 1060.88,851.39 1040.83,850.21 1020.79,848.78 1000.75,847.12 980.72,845.24 960.70,843.13 940.69,840.81 920.68,838.30 900.68,835.59 880.69,832.71 860.70,829.68 840.71,826.49 820.74,823.18 800.76,819.76 780.79,816.24 760.82,812.65 740.86,809.00 720.90,805.31 702.79,801.95"/>
        <lane id="1004_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="906.68" shape="1603.63,808.93 1583.49,811.30 1563.35,813.75 1543.21,816.25 1523.08,818.80 1502.94,821.36 1482.80,823.92 1462.67,826.46 1442.53,828.96 1422.40,831.41 1402.28,833.78 1382.16,836.05 1362.04,838.21 1341.93,840.25 1321.82,842.14 1301.72,843.87 1281.63,845.42 1261.54,846.79 1241.46,847.96 1221.39,848.92 1201.32,849.66 1181.26,850.17 1161.21,850.45 1141.16,850.49 1121.12,850.28 1101.09,849.83 1081.07,849.14 1061.05,848.20 1041.04,847.02 1021.03,845.59 1001.03,843.94 981.04,842.05 961.06,839.95 941.07,837.63 921.10,835.12 901.12,832.42 881.16,829.55 861.19,826.51 841.23,823.33 821.27,820.03 801.31,816.61 781.35,813.09 761.40,809.50 741.44,805.85 721.48,802.17 703.38,798.80"/>
    </edge>
    <edge id="1007" from="1007-AddedOnRampNode" to="82" priority="14" type="highway.motorway" spreadType="center" shape="602.85,782.13 601.43,781.88 581.46,778.46 561.49,775.16 541.52,771.98 521.54,768.94 501.56,766.07 481.57,763.37 461.58,760.85 441.58,758.54 421.58,756.44 401.57,754.55 381.55,752.89 361.53,751.47 341.50,750.29 321.46,749.35 301.42,748.66 281.37,748.21 261.31,748.01 241.24,748.05 221.17,748.33 201.09,748.85 181.01,749.59 160.92,750.55 140.82,751.73 120.72,753.10 100.61,754.66 80.49,756.39 60.38,758.29 40.25,760.33 20.13,762.50 0.00,764.78">
        <lane id="1007_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="601.68" shape="598.63,783.03 581.20,780.04 561.24,776.74 541.28,773.56 521.31,770.52 501.34,767.65 481.37,764.95 461.39,762.44 441.41,760.13 421.42,758.03 401.43,756.14 381.43,754.49 361.43,753.07 341.41,751.89 321.40,750.95 301.37,750.26 281.34,749.81 261.30,749.61 241.26,749.65 221.20,749.93 201.14,750.45 181.07,751.19 161.00,752.15 140.92,753.32 120.83,754.70 100.74,756.25 80.64,757.99 60.53,759.88 40.42,761.92 20.30,764.09 0.18,766.37"/>
        <lane id="1007_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="601.68" shape="599.18,779.88 581.73,776.89 561.75,773.58 541.77,770.39 521.78,767.36 501.78,764.48 481.78,761.78 461.77,759.26 441.76,756.95 421.74,754.84 401.71,752.96 381.68,751.30 361.63,749.88 341.58,748.69 321.53,747.75 301.46,747.06 281.39,746.61 261.31,746.41 241.23,746.45 221.14,746.73 201.04,747.25 180.94,747.99 160.83,748.96 140.72,750.13 120.60,751.50 100.48,753.07 80.35,754.80 60.22,756.70 40.09,758.74 19.95,760.91 -0.18,763.19"/>
    </edge>
    <edge id="1007-AddedOnRampEdge" from="117" to="1007-AddedOnRampNode" priority="14" type="highway.motorway" spreadType="center" shape="700.94,801.61 680.98,797.90 661.03,794.21 641.07,790.57 621.11,786.97 602.57,783.71">
        <lane id="1007-AddedOnRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="94.65" acceleration="1" shape="699.05,804.51 680.40,801.05 660.45,797.36 640.50,793.71 620.55,790.12 605.96,787.55"/>
        <lane id="1007-AddedOnRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="94.65" shape="699.63,801.36 680.98,797.90 661.03,794.21 641.07,790.57 621.11,786.97 606.51,784.40"/>
        <lane id="1007-AddedOnRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="94.65" shape="700.21,798.22 681.57,794.75 661.61,791.07 641.64,787.42 621.68,783.82 607.07,781.25"/>
    </edge>
    <edge id="1008#0" from="199" to="205" priority="11" type="highway.secondary" spreadType="center" shape="1043.66,401.90 1042.41,409.63 1039.20,416.77 1034.25,422.84 1027.88,427.42 1020.54,430.21 1012.73,431.01">
        <lane id="1008#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="33.91" shape="1042.61,408.42 1042.41,409.63 1039.20,416.77 1034.25,422.84 1027.88,427.42 1020.54,430.21 1019.22,430.34"/>
    </edge>
    <edge id="1008#1" from="205" to="211" priority="11" type="highway.secondary" spreadType="center" shape="1012.73,431.01 1004.98,429.76 997.81,426.56 991.72,421.62 987.11,415.28 984.32,407.97 983.51,400.18">
        <lane id="1008#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="33.69" shape="1006.29,429.97 1004.98,429.76 997.81,426.56 991.72,421.62 987.11,415.28 984.32,407.97 984.21,406.97"/>
    </edge>
    <edge id="1008#2" from="211" to="217" priority="11" type="highway.secondary" spreadType="center" shape="983.51,400.18 984.76,392.45 987.97,385.31 992.93,379.24 999.29,374.66 1006.63,371.87 1014.44,371.07">
        <lane id="1008#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="32.03" shape="984.93,392.08 987.97,385.31 992.93,379.24 999.29,374.66 1006.63,371.87 1007.70,371.76"/>
    </edge>
    <edge id="1008#3" from="217" to="199" priority="11" type="highway.secondary" spreadType="center" shape="1014.44,371.07 1022.20,372.31 1029.36,375.52 1035.46,380.45 1040.06,386.80 1042.86,394.11 1043.66,401.90">
        <lane id="1008#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="32.43" shape="1022.27,372.35 1029.36,375.52 1035.46,380.45 1040.06,386.80 1042.86,394.11 1042.97,395.25"/>
    </edge>
    <edge id="1009" from="205" to="173" priority="11" type="highway.secondary" shape="1012.73,431.01 1012.16,450.99 1011.59,470.97 1011.02,490.95 1010.45,510.92 1009.88,530.90 1009.31,550.88 1008.74,570.86 1008.17,590.84 1007.60,610.82 1007.03,630.80 1006.45,650.78">
        <lane id="1009_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="211.16" shape="1014.20,435.75 1013.76,451.03 1013.19,471.01 1012.62,490.99 1012.05,510.97 1011.48,530.95 1010.91,550.93 1010.34,570.91 1009.77,590.89 1009.19,610.87 1008.62,630.85 1008.17,646.83"/>
    </edge>
    <edge id="1010" from="173" to="188" priority="11" type="highway.secondary" shape="1006.45,650.78 1005.88,670.76 1005.31,690.74 1004.74,710.72 1004.17,730.69 1003.60,750.67 1003.03,770.65 1002.46,790.63 1001.89,810.61 1001.32,830.59 1000.75,850.57 1000.18,870.55 999.61,890.53 999.04,910.51 998.47,930.49 997.90,950.46">
        <lane id="1010_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="290.27" shape="1007.94,654.82 1007.48,670.80 1006.91,690.78 1006.34,710.76 1005.77,730.74 1005.20,750.72 1004.63,770.70 1004.06,790.68 1003.49,810.66 1002.92,830.64 1002.35,850.61 1001.78,870.59 1001.21,890.57 1000.64,910.55 1000.07,930.53 999.65,944.97"/>
    </edge>
    <edge id="1011" from="188" to="198" priority="11" type="highway.secondary" shape="997.90,950.46 997.33,970.44 996.76,990.42 996.19,1010.40 995.61,1030.38 995.04,1050.36 994.47,1070.34 993.90,1090.32 993.33,1110.30 992.76,1130.28 992.19,1150.26">
        <lane id="1011_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="194.98" shape="999.36,955.40 998.93,970.49 998.36,990.47 997.78,1010.45 997.21,1030.43 996.64,1050.41 996.07,1070.38 995.50,1090.36 994.93,1110.34 994.36,1130.32 993.79,1150.30"/>
    </edge>
    <edge id="1012" from="36" to="173" priority="9" type="highway.motorway_link" spreadType="center" shape="702.57,779.33 735.59,789.14 768.66,792.32 800.66,793.50 831.30,792.62 860.35,789.56 887.52,784.27 912.57,776.64 935.23,766.59 955.25,754.04 972.35,738.90 986.28,721.09 996.79,700.52 1003.60,677.11 1006.45,650.78">
        <lane id="1012_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="374.94" shape="704.78,779.99 735.59,789.14 768.66,792.32 800.66,793.50 831.30,792.62 860.35,789.56 887.52,784.27 912.57,776.64 935.23,766.59 955.25,754.04 972.35,738.90 986.28,721.09 996.79,700.52 1003.60,677.11 1006.02,654.76"/>
    </edge>
    <edge id="1013" from="188" to="117" priority="9" type="highway.motorway_link" spreadType="center" shape="997.90,950.46 980.74,948.20 963.55,942.72 946.17,934.49 928.46,923.99 910.27,911.71 891.47,898.13 871.90,883.72 851.41,868.97 829.87,854.34 807.13,840.34 783.04,827.42 757.46,816.08 730.24,806.79 700.36,804.75">
        <lane id="1013_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="327.75" shape="990.97,949.55 980.74,948.20 963.55,942.72 946.17,934.49 928.46,923.99 910.27,911.71 891.47,898.13 871.90,883.72 851.41,868.97 829.87,854.34 807.13,840.34 783.04,827.42 757.46,816.08 730.24,806.79 702.24,804.88"/>
    </edge>
    <edge id="1014" from="211" to="278" priority="10" type="highway.tertiary" shape="983.51,400.18 963.82,387.15 944.11,374.66 924.37,363.23 904.59,353.35 884.75,345.41 864.85,339.74 844.87,336.57 824.82,335.99 804.70,338.03 784.50,342.55 764.24,349.35 743.93,358.09 723.57,368.37 703.18,379.71 682.78,391.60 662.38,403.49 641.99,414.84 621.63,425.12 601.31,433.86 581.06,440.65 560.86,445.18 540.74,447.21 520.69,446.64 500.72,443.47 480.81,437.80 460.97,429.86 441.19,419.98 421.45,408.56 401.74,396.07 382.05,383.04">
        <lane id="1014_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="649.54" shape="976.62,397.54 962.95,388.49 943.28,376.03 923.61,364.64 903.93,354.81 884.23,346.93 864.50,341.31 844.72,338.16 824.88,337.60 804.95,339.61 784.93,344.10 764.82,350.84 744.61,359.54 724.32,369.78 703.98,381.10 683.58,392.98 663.17,404.88 642.74,416.25 622.31,426.57 601.89,435.35 581.49,442.20 561.12,446.76 540.80,448.81 520.54,448.24 500.37,445.03 480.29,439.31 460.32,431.32 440.43,421.39 420.62,409.93 400.87,397.41 381.16,384.37"/>
    </edge>
    <edge id="1015" from="278" to="16" priority="9" type="highway.motorway_link" spreadType="center" shape="382.05,383.04 347.99,386.10 317.33,396.63 290.16,413.55 266.58,435.81 246.70,462.35 230.63,492.09 218.46,523.99 210.31,556.98 206.27,589.99 206.44,621.97 210.94,651.85 219.86,678.58 233.31,701.08 251.40,718.31 274.21,729.19 302.04,727.88">
        <lane id="1015_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="487.69" shape="377.44,383.45 347.99,386.10 317.33,396.63 290.16,413.55 266.58,435.81 246.70,462.35 230.63,492.09 218.46,523.99 210.31,556.98 206.27,589.99 206.44,621.97 210.94,651.85 219.86,678.58 233.31,701.08 251.40,718.31 274.21,729.19 300.26,727.96"/>
    </edge>
    <edge id="1016" from="199" to="318" priority="10" type="highway.tertiary" shape="1043.66,401.90 1063.73,401.80 1083.83,400.38 1103.98,397.62 1124.16,393.53 1144.38,388.11 1164.64,381.36 1184.93,373.27 1205.27,363.86 1225.64,353.11 1246.05,341.03 1266.50,327.62 1286.99,312.87 1307.51,296.80 1328.08,279.39 1348.68,260.65 1369.32,240.58 1390.00,219.18 1410.71,196.44 1431.47,172.37 1452.26,146.97 1473.09,120.24 1493.96,92.18 1514.87,62.79 1535.82,32.06 1556.80,0.00">
        <lane id="1016_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="672.86" shape="1048.57,400.28 1063.67,400.20 1083.67,398.79 1103.71,396.04 1123.79,391.97 1143.92,386.58 1164.09,379.86 1184.30,371.80 1204.56,362.42 1224.86,351.71 1245.21,339.67 1265.59,326.30 1286.03,311.59 1306.50,295.56 1327.02,278.19 1347.58,259.48 1368.18,239.45 1388.83,218.08 1409.52,195.38 1430.24,171.34 1451.01,145.97 1471.82,119.27 1492.67,91.24 1513.56,61.87 1534.48,31.17 1555.46,-0.88"/>
    </edge>
    <edge id="1017" from="217" to="333" priority="10" type="highway.tertiary" shape="1014.44,371.07 1024.93,351.37 1034.81,331.66 1043.49,311.91 1050.46,292.12 1055.35,272.26 1057.86,252.34 1057.89,232.34 1055.47,212.28 1050.78,192.15 1044.14,171.96 1036.02,151.74 1026.95,131.48 1017.52,111.22 1008.36,90.96 1000.08,70.73">
        <lane id="1017_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="311.81" shape="1016.22,364.33 1023.51,350.64 1033.36,330.98 1042.00,311.33 1048.93,291.66 1053.77,271.97 1056.26,252.24 1056.29,232.44 1053.89,212.56 1049.23,192.58 1042.64,172.51 1034.55,152.36 1025.49,132.15 1016.06,111.89 1006.89,91.59 998.60,71.34"/>
    </edge>

    <tlLogic id="188" type="static" programID="0" offset="0">
        <phase duration="82" state="GgGG"/>
        <phase duration="3"  state="yyyy"/>
        <phase duration="5"  state="rrrr"/>
    </tlLogic>

    <junction id="1" type="dead_end" x="0.45" y="748.79" incLanes="" intLanes="" shape="0.81,751.97 0.09,745.61"/>
    <junction id="1000#1-AddedOffRampNode" type="priority" x="603.30" y="766.15" incLanes="1000#1_0 1000#1_1" intLanes=":1000#1-AddedOffRampNode_0_0 :1000#1-AddedOffRampNode_0_1 :1000#1-AddedOffRampNode_0_2" shape="606.69,770.00 608.35,760.54 605.22,760.83 603.05,762.01 601.72,762.39 599.92,762.32 598.81,768.62">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1000#1-AddedOnRampNode" type="priority" x="401.69" y="738.54" incLanes="1000#1-AddedOnRampEdge_0 1000#1-AddedOnRampEdge_1 1000#1-AddedOnRampEdge_2" intLanes=":1000#1-AddedOnRampNode_0_0 :1000#1-AddedOnRampNode_0_1" shape="405.40,742.10 405.93,735.72 402.98,734.61 402.08,733.76 401.18,732.91 399.99,732.21 398.23,731.83 397.44,741.40">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1007-AddedOnRampNode" type="priority" x="602.85" y="782.13" incLanes="1007-AddedOnRampEdge_0 1007-AddedOnRampEdge_1 1007-AddedOnRampEdge_2" intLanes=":1007-AddedOnRampNode_0_0 :1007-AddedOnRampNode_0_1" shape="605.68,789.13 607.34,779.68 599.46,778.30 598.35,784.60 601.20,785.93 602.84,787.79 603.96,788.59">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="117" type="priority" x="701.23" y="800.03" incLanes="1004_0 1004_1 1013_0" intLanes=":117_0_0 :117_0_1 :117_2_0" shape="701.95,806.46 703.67,797.23 700.51,796.64 698.75,806.08 699.93,806.29 700.34,806.34 700.76,806.38 701.26,806.42">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="16" type="priority" x="301.87" y="732.67" incLanes="1000#0_0 1000#0_1 1015_0" intLanes=":16_0_0 :16_0_1 :16_2_0" shape="303.17,735.92 303.50,726.33 300.30,726.36 300.08,735.83">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="162" type="dead_end" x="1603.81" y="810.52" incLanes="" intLanes="" shape="1603.44,807.35 1604.19,813.70"/>
    <junction id="173" type="priority" x="1006.45" y="650.78" incLanes="1009_0 -1010_0 1012_0" intLanes=":173_0_0 :173_1_0 :173_2_0 :173_3_0" shape="1009.77,646.87 1003.37,646.69 1003.14,654.69 1006.34,654.78 1006.48,648.07 1006.43,644.05 1006.20,642.70 1005.79,644.02 1005.20,648.03 1004.42,654.71 1009.54,654.87">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="0100" cont="0"/>
        <request index="2" response="0010" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="188" type="traffic_light" x="997.90" y="950.46" incLanes="1010_0 -1011_0" intLanes=":188_0_0 :188_4_0 :188_2_0 :188_3_0" shape="1001.25,945.01 994.86,944.83 994.40,946.78 993.88,947.42 993.17,947.83 992.27,948.01 991.18,947.96 990.76,951.14 992.91,951.82 993.66,952.43 994.18,953.20 994.48,954.14 994.56,955.26 1000.96,955.44">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="198" type="dead_end" x="992.19" y="1150.26" incLanes="1011_0" intLanes="" shape="992.19,1150.26 995.39,1150.35 992.19,1150.26"/>
    <junction id="199" type="priority" x="1043.66" y="401.90" incLanes="-1016_0 1008#3_0" intLanes=":199_0_0 :199_1_0 :199_2_0" shape="1048.59,405.08 1048.56,398.68 1046.51,398.28 1045.75,397.79 1045.17,397.09 1044.78,396.19 1044.56,395.09 1041.38,395.41 1041.65,398.12 1041.81,400.14 1041.83,401.81 1041.72,403.47 1041.45,405.47 1041.03,408.16 1044.19,408.67 1044.93,406.68 1045.58,405.98 1046.40,405.48 1047.41,405.18">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="205" type="priority" x="1012.73" y="431.01" incLanes="1008#0_0 -1009_0" intLanes=":205_0_0 :205_1_0 :205_2_0" shape="1019.39,431.94 1019.06,428.75 1016.40,429.02 1014.42,429.16 1012.78,429.18 1011.15,429.07 1009.18,428.81 1006.54,428.39 1006.03,431.55 1007.95,432.25 1008.61,432.85 1009.07,433.61 1009.33,434.53 1009.40,435.62 1015.79,435.80 1016.24,433.81 1016.74,433.08 1017.44,432.52 1018.32,432.14">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="010" foes="010" cont="0"/>
    </junction>
    <junction id="211" type="priority" x="983.51" y="400.18" incLanes="1008#1_0 -1014_0" intLanes=":211_0_0 :211_1_0 :211_2_0" shape="982.62,407.14 985.80,406.81 985.40,403.70 985.01,401.33 984.79,399.35 984.88,397.43 985.42,395.21 986.56,392.35 983.29,391.81 982.17,393.50 981.53,393.93 980.83,394.08 980.08,393.95 979.27,393.54 975.74,398.87 977.73,400.29 979.38,401.70 980.70,403.08 981.67,404.45 982.32,405.80">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="010" foes="010" cont="0"/>
    </junction>
    <junction id="217" type="priority" x="1014.44" y="371.07" incLanes="-1017_0 1008#2_0" intLanes=":217_0_0 :217_1_0 :217_2_0" shape="1022.00,373.98 1022.53,370.75 1020.54,370.00 1020.03,369.39 1019.85,368.61 1019.99,367.68 1020.46,366.58 1014.81,363.57 1013.69,365.48 1012.54,367.06 1011.34,368.32 1010.11,369.26 1008.84,369.87 1007.53,370.17 1007.86,373.35 1010.90,372.95 1013.22,372.55 1015.15,372.31 1017.03,372.37 1019.20,372.88">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="278" type="priority" x="382.05" y="383.04" incLanes="1014_0" intLanes=":278_0_0" shape="380.33,385.74 383.86,380.40 381.66,379.89 380.78,380.32 379.86,380.93 378.75,381.52 377.30,381.86 377.58,385.05 378.66,385.00 379.04,385.05 379.41,385.18 379.81,385.41">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="318" type="dead_end" x="1556.80" y="0.00" incLanes="1016_0" intLanes="" shape="1556.80,-0.00 1554.12,-1.75 1556.80,-0.00"/>
    <junction id="333" type="dead_end" x="1000.08" y="70.73" incLanes="1017_0" intLanes="" shape="1000.08,70.73 997.12,71.94 1000.08,70.73"/>
    <junction id="36" type="priority" x="701.69" y="784.05" incLanes="1000#1-AddedOffRampEdge_0 1000#1-AddedOffRampEdge_1 1000#1-AddedOffRampEdge_2" intLanes=":36_0_0 :36_1_0 :36_1_1" shape="702.55,787.46 705.24,778.45 703.81,778.03 703.31,777.89 702.81,777.77 702.19,777.64 701.35,777.48 699.60,786.92">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="81" type="dead_end" x="1604.27" y="794.54" incLanes="1001_0 1001_1" intLanes="" shape="1603.90,791.36 1604.65,797.72"/>
    <junction id="82" type="dead_end" x="0.00" y="764.78" incLanes="1007_0 1007_1" intLanes="" shape="0.36,767.96 -0.36,761.60"/>

    <junction id=":188_4_0" type="internal" x="999.05" y="947.39" incLanes=":188_1_0 -1011_0" intLanes=":188_2_0 :188_3_0"/>

    <connection from="-1009" to="1008#1" fromLane="0" toLane="0" via=":205_2_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1010" to="-1009" fromLane="0" toLane="0" via=":173_1_0" dir="s" state="M"/>
    <connection from="-1011" to="1013" fromLane="0" toLane="0" via=":188_2_0" tl="188" linkIndex="2" dir="r" state="O"/>
    <connection from="-1011" to="-1010" fromLane="0" toLane="0" via=":188_3_0" tl="188" linkIndex="3" dir="s" state="O"/>
    <connection from="-1014" to="1008#2" fromLane="0" toLane="0" via=":211_2_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1016" to="1008#0" fromLane="0" toLane="0" via=":199_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1017" to="1008#3" fromLane="0" toLane="0" via=":217_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="1000#0" to="1000#1-AddedOnRampEdge" fromLane="0" toLane="1" via=":16_0_0" dir="s" state="M"/>
    <connection from="1000#0" to="1000#1-AddedOnRampEdge" fromLane="1" toLane="2" via=":16_0_1" dir="s" state="M"/>
    <connection from="1000#1" to="1000#1-AddedOffRampEdge" fromLane="0" toLane="0" via=":1000#1-AddedOffRampNode_0_0" dir="s" state="M"/>
    <connection from="1000#1" to="1000#1-AddedOffRampEdge" fromLane="0" toLane="1" via=":1000#1-AddedOffRampNode_0_1" dir="s" state="M"/>
    <connection from="1000#1" to="1000#1-AddedOffRampEdge" fromLane="1" toLane="2" via=":1000#1-AddedOffRampNode_0_2" dir="s" state="M"/>
    <connection from="1000#1-AddedOffRampEdge" to="1012" fromLane="0" toLane="0" via=":36_0_0" dir="L" state="M"/>
    <connection from="1000#1-AddedOffRampEdge" to="1001" fromLane="1" toLane="0" via=":36_1_0" dir="s" state="M"/>
    <connection from="1000#1-AddedOffRampEdge" to="1001" fromLane="2" toLane="1" via=":36_1_1" dir="s" state="M"/>
    <connection from="1000#1-AddedOnRampEdge" to="1000#1" fromLane="1" toLane="0" via=":1000#1-AddedOnRampNode_0_0" dir="s" state="M"/>
    <connection from="1000#1-AddedOnRampEdge" to="1000#1" fromLane="2" toLane="1" via=":1000#1-AddedOnRampNode_0_1" dir="s" state="M"/>
    <connection from="1004" to="1007-AddedOnRampEdge" fromLane="0" toLane="1" via=":117_0_0" dir="s" state="M"/>
    <connection from="1004" to="1007-AddedOnRampEdge" fromLane="1" toLane="2" via=":117_0_1" dir="s" state="M"/>
    <connection from="1007-AddedOnRampEdge" to="1007" fromLane="1" toLane="0" via=":1007-AddedOnRampNode_0_0" dir="s" state="M"/>
    <connection from="1007-AddedOnRampEdge" to="1007" fromLane="2" toLane="1" via=":1007-AddedOnRampNode_0_1" dir="s" state="M"/>
    <connection from="1008#0" to="1009" fromLane="0" toLane="0" via=":205_0_0" dir="r" state="M"/>
    <connection from="1008#0" to="1008#1" fromLane="0" toLane="0" via=":205_1_0" dir="s" state="M"/>
    <connection from="1008#1" to="1014" fromLane="0" toLane="0" via=":211_0_0" dir="r" state="M"/>
    <connection from="1008#1" to="1008#2" fromLane="0" toLane="0" via=":211_1_0" dir="s" state="M"/>
    <connection from="1008#2" to="1017" fromLane="0" toLane="0" via=":217_1_0" dir="r" state="M"/>
    <connection from="1008#2" to="1008#3" fromLane="0" toLane="0" via=":217_2_0" dir="s" state="M"/>
    <connection from="1008#3" to="1016" fromLane="0" toLane="0" via=":199_1_0" dir="r" state="M"/>
    <connection from="1008#3" to="1008#0" fromLane="0" toLane="0" via=":199_2_0" dir="s" state="M"/>
    <connection from="1009" to="1010" fromLane="0" toLane="0" via=":173_0_0" dir="s" state="M"/>
    <connection from="1010" to="1011" fromLane="0" toLane="0" via=":188_0_0" tl="188" linkIndex="0" dir="s" state="O"/>
    <connection from="1010" to="1013" fromLane="0" toLane="0" via=":188_1_0" tl="188" linkIndex="1" dir="l" state="o"/>
    <connection from="1012" to="-1009" fromLane="0" toLane="0" via=":173_2_0" dir="s" state="m"/>
    <connection from="1012" to="1010" fromLane="0" toLane="0" via=":173_3_0" dir="l" state="m"/>
    <connection from="1013" to="1007-AddedOnRampEdge" fromLane="0" toLane="0" via=":117_2_0" dir="s" state="M"/>
    <connection from="1014" to="1015" fromLane="0" toLane="0" via=":278_0_0" dir="s" state="M"/>
    <connection from="1015" to="1000#1-AddedOnRampEdge" fromLane="0" toLane="0" via=":16_2_0" dir="s" state="M"/>

    <connection from=":1000#1-AddedOffRampNode_0" to="1000#1-AddedOffRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1000#1-AddedOffRampNode_0" to="1000#1-AddedOffRampEdge" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1000#1-AddedOffRampNode_0" to="1000#1-AddedOffRampEdge" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1000#1-AddedOnRampNode_0" to="1000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1000#1-AddedOnRampNode_0" to="1000#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1007-AddedOnRampNode_0" to="1007" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1007-AddedOnRampNode_0" to="1007" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":117_0" to="1007-AddedOnRampEdge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":117_0" to="1007-AddedOnRampEdge" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":117_2" to="1007-AddedOnRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_0" to="1000#1-AddedOnRampEdge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":16_0" to="1000#1-AddedOnRampEdge" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":16_2" to="1000#1-AddedOnRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":173_0" to="1010" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":173_1" to="-1009" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":173_2" to="-1009" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":173_3" to="1010" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":188_0" to="1011" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":188_1" to="1013" fromLane="0" toLane="0" via=":188_4_0" dir="l" state="m"/>
    <connection from=":188_4" to="1013" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":188_2" to="1013" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":188_3" to="-1010" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":199_0" to="1008#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":199_1" to="1016" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":199_2" to="1008#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":205_0" to="1009" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":205_1" to="1008#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":205_2" to="1008#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":211_0" to="1014" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":211_1" to="1008#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":211_2" to="1008#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":217_0" to="1008#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":217_1" to="1017" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":217_2" to="1008#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":278_0" to="1015" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36_0" to="1012" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":36_1" to="1001" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36_1" to="1001" fromLane="1" toLane="1" dir="s" state="M"/>

    <roundabout nodes="199 205 211 217" edges="1008#0 1008#1 1008#2 1008#3"/>

</net>
