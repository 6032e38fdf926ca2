<?xml version="1.0" encoding="UTF-8"?>
<!-- Background traffic on networks/urban: cars on random routes through the grid, crossing the ego's
     loop at every junction, a traffic light at the centre. -->
<routes>
    <vType id="car" vClass="passenger" speedFactor="normc(0.95,0.1,0.7,1.2)" sigma="0.5"/>
    <route id="ns_west" edges="j02_j01 j01_j00"/>
    <route id="we_mid" edges="j01_j11 j11_j21"/>
    <route id="sn_mid" edges="j10_j11 j11_j12"/>
    <route id="ew_top" edges="j22_j12 j12_j02"/>
    <route id="cross" edges="j00_j10 j10_j11 j11_j01 j01_j02"/>
    <flow id="f_we" type="car" route="we_mid" begin="0" end="3600" probability="0.0833" departSpeed="max"/>
    <flow id="f_sn" type="car" route="sn_mid" begin="0" end="3600" probability="0.0833" departSpeed="max"/>
    <flow id="f_top" type="car" route="ew_top" begin="0" end="3600" probability="0.0556" departSpeed="max"/>
    <flow id="f_west" type="car" route="ns_west" begin="0" end="3600" probability="0.0417" departSpeed="max"/>
    <flow id="f_cross" type="car" route="cross" begin="0" end="3600" probability="0.0417" departSpeed="max"/>
</routes>
