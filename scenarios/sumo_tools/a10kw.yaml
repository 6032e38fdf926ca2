# The A10 motorway ring at Berlin's Kreuz West, OSM, a net that ships with sumo-tools (game/A10KW/osm.net.xml): a random route of at least 1000 m for each seed among
# generated traffic; the real-network table in the README drives it.
net: /usr/share/sumo/tools/game/A10KW/osm.net.xml
ego:
  plant: dynamic
  route: {random: {min_length: 1000}}
  speed: 10
traffic: {density: 2}
seed: 1
# Its lights are static programs for the game's player to switch: off, the motorway flows.
sumo_args: ["--tls.all-off", "true"]
