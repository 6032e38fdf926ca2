# A mountain road drawn with a shape point every metre (see networks/mountain), 500 veh/h of traffic:
# the co-simulation speed benchmark's scenario.
net: ../networks/mountain/mountain.net.xml
routes: [mountain.rou.xml]
ego:
  plant: dynamic        # saturating tyres; the bundled policies are trained on it
  route: [e1, e2, e3, e4]
  depart_pos: 10.0
  speed: 20.0
duration: 150
seed: 3
