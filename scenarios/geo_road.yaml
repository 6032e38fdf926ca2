# A geo-referenced S-curve road (UTM 32N): recordings carry lon/lat GeoJSON.
net: ../networks/geo_road/geo_road.net.xml
routes: [geo_road.rou.xml]
ego:
  plant: dynamic        # saturating tyres; the bundled policies are trained on it
  route: [e1, e2]
  depart_pos: 20.0
  speed: 14.0
duration: 90
seed: 2
