# A road that loops over itself (an overpass without a junction) among random traffic.
net: ../networks/overpass/overpass.net.xml
routes: [overpass.rou.xml]
ego:
  plant: dynamic        # saturating tyres; the bundled policies are trained on it
  route: [e1, e2, e3, e4, e5]
  depart_pos: 20.0
  speed: 12.0
seed: 3
