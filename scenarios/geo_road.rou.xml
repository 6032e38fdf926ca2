<?xml version="1.0" encoding="UTF-8"?>
<!-- Background traffic on networks/geo_road: oncoming cars and a slower car ahead. -->
<routes>
    <vType id="car" vClass="passenger" speedFactor="normc(0.9,0.1,0.6,1.1)" sigma="0.5"/>
    <route id="east" edges="e1 e2"/>
    <route id="west" edges="-e2 -e1"/>
    <flow id="oncoming" type="car" route="west" begin="0" end="3600" probability="0.1111" departSpeed="max"/>
    <flow id="ahead" type="car" route="east" begin="0" end="3600" probability="0.0333" departSpeed="max"/>
</routes>
