<?xml version="1.0" encoding="UTF-8"?>
<!-- Background traffic on networks/hairpin: oncoming cars down the switchbacks, and slow climbers ahead
     of the ego (a bus and cars), which it must follow: one lane each way, no overtaking. -->
<routes>
    <vType id="car" vClass="passenger" speedFactor="normc(0.9,0.1,0.6,1.1)" sigma="0.5"/>
    <vType id="bus" vClass="bus" length="11.0" maxSpeed="9.0" accel="0.8" decel="4.0" sigma="0.2"/>
    <route id="up" edges="e1 e2 e3 e4 e5"/>
    <route id="down" edges="-e5 -e4 -e3 -e2 -e1"/>
    <flow id="down_car" type="car" route="down" begin="0" end="3600" probability="0.1" departSpeed="max"/>
    <vehicle id="bus_ahead" type="bus" route="up" depart="0" departPos="200" departSpeed="max"/>
    <flow id="up_car" type="car" route="up" begin="20" end="3600" probability="0.0333" departSpeed="max"/>
</routes>
