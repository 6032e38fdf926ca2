<?xml version="1.0" encoding="UTF-8"?>
<!-- Background traffic on networks/overpass: cars along the whole loop, departing at random (a Bernoulli
     trial each second, so arrivals change with the seed), some of them on the bridge while the ego is below. -->
<routes>
    <vType id="car" vClass="passenger" speedFactor="normc(0.9,0.1,0.6,1.2)" sigma="0.5"/>
    <route id="loop" edges="e1 e2 e3 e4 e5"/>
    <flow id="loop_car" type="car" route="loop" begin="0" end="3600" probability="0.08" departSpeed="max"/>
</routes>
