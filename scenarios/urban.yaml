# Round the outside of an urban 2 x 2 block grid: eight junctions with 90-degree turns, cross traffic.
net: ../networks/urban/urban.net.xml
routes: [urban.rou.xml]
ego:
  plant: dynamic        # saturating tyres; the bundled policies are trained on it
  route: [j00_j10, j10_j20, j20_j21, j21_j22, j22_j12, j12_j02, j02_j01, j01_j00]
  depart_pos: 20.0
  speed: 11.0
duration: 150
seed: 5
