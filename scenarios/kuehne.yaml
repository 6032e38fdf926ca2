# An OpenStreetMap import that ships with sumo-tools (the traffic game's kuehne net): a random route of at least
# 500 m for each seed among generated traffic; a validation net (dense junctions, stop-and-go).
net: /usr/share/sumo/tools/game/kuehne/kuehne.net.xml
ego:
  plant: dynamic
  route: {random: {min_length: 500}}
  speed: 10
traffic: {density: 2}
seed: 1
