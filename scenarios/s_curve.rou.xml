<?xml version="1.0" encoding="UTF-8"?>
<!-- Background traffic on networks/s_curve: cars with spread desired speeds that change lanes to pass,
     slower trucks ahead of the ego, and oncoming traffic. -->
<routes>
    <vType id="car" vClass="passenger" speedFactor="normc(1.0,0.1,0.7,1.3)" lcSpeedGain="2.0" sigma="0.5"/>
    <vType id="truck" vClass="truck" length="12.0" maxSpeed="16.0" accel="1.0" decel="4.0" sigma="0.3"/>
    <route id="forward" edges="e1 e2 e3 e4"/>
    <route id="backward" edges="-e4 -e3 -e2 -e1"/>
    <flow id="fwd_car" type="car" route="forward" begin="0" end="3600" probability="0.1667" departLane="random" departSpeed="max"/>
    <flow id="bwd_car" type="car" route="backward" begin="0" end="3600" probability="0.1389" departLane="random" departSpeed="max"/>
    <flow id="fwd_truck" type="truck" route="forward" begin="5" end="3600" probability="0.0167" departLane="0" departSpeed="max"/>
</routes>
