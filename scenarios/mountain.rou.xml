<?xml version="1.0" encoding="UTF-8"?>
<!-- Background traffic on networks/mountain: 500 veh/h, both ways (departures by probability: they vary with the seed). -->
<routes>
    <vType id="car" vClass="passenger" speedFactor="normc(0.9,0.1,0.6,1.1)" sigma="0.5"/>
    <route id="up" edges="e1 e2 e3 e4"/>
    <route id="down" edges="-e4 -e3 -e2 -e1"/>
    <flow id="oncoming" type="car" route="down" begin="0" end="3600" probability="0.0694" departSpeed="max"/>
    <flow id="ahead" type="car" route="up" begin="0" end="3600" probability="0.0694" departSpeed="max"/>
</routes>
