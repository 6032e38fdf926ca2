<?xml version="1.0" encoding="UTF-8"?>
<!-- Background traffic on networks/ring: a dense two-lane flow with spread desired speeds, so cars
     change lanes around the ego; a slower van in the right lane. -->
<routes>
    <vType id="car" vClass="passenger" speedFactor="normc(1.0,0.15,0.6,1.3)" lcSpeedGain="3.0" lcKeepRight="1.0" sigma="0.5"/>
    <vType id="van" vClass="delivery" length="6.5" maxSpeed="14.0" sigma="0.3"/>
    <route id="lap" edges="e1 e2 e3 e4"/>
    <flow id="ring_car" type="car" route="lap" begin="0" end="3600" probability="0.25" departLane="random" departSpeed="max"/>
    <vehicle id="van_slow" type="van" route="lap" depart="2" departLane="0" departPos="0" departSpeed="max"/>
</routes>
