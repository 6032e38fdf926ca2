# A mountain road with four switchbacks (R 15/12 m), a bus climbing ahead and oncoming traffic.
net: ../networks/hairpin/hairpin.net.xml
routes: [hairpin.rou.xml]
ego:
  plant: dynamic        # saturating tyres; the bundled policies are trained on it
  route: [e1, e2, e3, e4, e5]
  depart_pos: 30.0
  speed: 12.0
duration: 150
seed: 7
