<?xml version="1.0" encoding="UTF-8"?>
<!-- Background traffic on networks/highway: three lanes of cars and trucks; the ego comes in on the
     ramp and has to merge from the acceleration lane. -->
<routes>
    <vType id="car" vClass="passenger" speedFactor="normc(1.0,0.1,0.7,1.2)" lcSpeedGain="2.0" sigma="0.5"/>
    <vType id="truck" vClass="truck" length="16.0" maxSpeed="25.0" accel="0.8" decel="4.0" sigma="0.3"/>
    <route id="main" edges="h1 h2 h3"/>
    <flow id="main_car" type="car" route="main" begin="0" end="3600" probability="0.5" departLane="random" departSpeed="max"/>
    <flow id="main_truck" type="truck" route="main" begin="0" end="3600" probability="0.0667" departLane="1" departSpeed="max"/>
</routes>
