# An oval ring road, 1.25 laps among lane-changing traffic.
net: ../networks/ring/ring.net.xml
routes: [ring.rou.xml]
ego:
  plant: dynamic        # saturating tyres; the bundled policies are trained on it
  route: [e1, e2, e3, e4, e1]
  lane: 1
  depart_pos: 60.0
  speed: 18.0
duration: 120
seed: 11
