# Merge from the on-ramp onto a curved three-lane highway (the reference changes lane on h2).
net: ../networks/highway/highway.net.xml
routes: [highway.rou.xml]
ego:
  plant: dynamic        # saturating tyres; the bundled policies are trained on it
  route: [ramp, h2, h3]
  depart_pos: 10.0
  speed: 25.0
duration: 90
seed: 3
