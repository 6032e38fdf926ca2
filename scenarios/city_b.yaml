# city_b, a generated city grid imported with netconvert's OSM import (networks/generate.py city_b): jittered
# junctions, kinked and curved streets; a random route of at least 500 m for each seed among generated traffic.
net: ../networks/city_b/city_b.net.xml
ego:
  plant: dynamic
  route: {random: {min_length: 500}}
  speed: 10
traffic: {density: 2}
seed: 1
# Without SUMO's sublane model: SUMO 1.15 aborts in it (MSLCM_SL2015, `curr.lane != nullptr`) when an exploring
# ego is moved from one internal lane of a junction onto another; training drives this net.
lateral_resolution: 0
