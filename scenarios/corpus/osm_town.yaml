# osm_town, imported from a hand-written OpenStreetMap extract (motorway over a local road, ramps,
# roundabout): a random route of at least 500 m for each seed among generated traffic.
net: ../../networks/osm_town/osm_town.net.xml
ego:
  plant: dynamic        # saturating tyres; the bundled policies are trained on it
  route: {random: {min_length: 500}}
  speed: 10
traffic: {density: 2}
seed: 1
