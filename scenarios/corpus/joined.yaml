# Bologna (acosta and pasubio joined, 53 passenger lane-km), the largest OpenStreetMap import that ships
# with sumo-tools: a random route of at least 500 m per seed among generated traffic. The co-simulation
# speed benchmark's large net (`frenettrack bench cosim scenarios/corpus/joined.yaml --traffic 0,100,1000,5000`).
net: /usr/share/sumo/tools/sumolib/scenario/scenarios/RealWorld/joined/joined_buslanes.net.xml
ego:
  plant: dynamic        # saturating tyres; the bundled policies are trained on it
  route: {random: {min_length: 500}}
  speed: 10
traffic: {density: 2}
seed: 1
