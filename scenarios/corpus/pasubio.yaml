# Bologna (pasubio), an OpenStreetMap import that ships with sumo-tools: a random route of at least 500 m for
# each seed among generated traffic (the corpus test runs seeds 1..20).
net: /usr/share/sumo/tools/sumolib/scenario/scenarios/RealWorld/pasubio/pasubio_buslanes.net.xml
ego:
  plant: dynamic        # saturating tyres; the bundled policies are trained on it
  route: {random: {min_length: 500}}
  speed: 10
traffic: {density: 2}
seed: 1
