# A motorway stretch with ramps (the game's), a net that ships with sumo-tools (game/highway/highway.net.xml): a random route of at least 1000 m for each seed among
# generated traffic; the real-network table in the README drives it.
net: /usr/share/sumo/tools/game/highway/highway.net.xml
ego:
  plant: dynamic
  route: {random: {min_length: 1000}}
  speed: 10
traffic: {density: 2}
seed: 1
# Its lights are static programs for the game's player to switch (red or green for up to 10,000 s): off,
# traffic flows by the junctions' right of way.
sumo_args: ["--tls.all-off", "true"]
