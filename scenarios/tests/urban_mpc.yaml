# Regression test: mpc on networks/urban (urban's traffic); run by `frenettrack test scenarios/tests`.
net: ../../networks/urban/urban.net.xml
routes: [../urban.rou.xml]
ego: {route: [j00_j10, j10_j20, j20_j21, j21_j22, j22_j12, j12_j02, j02_j01, j01_j00], depart_pos: 20.0, speed: 11.0, plant: kinematic}   # the classic controllers' own model: the criteria are set for it
duration: 150
seed: 5
controller: mpc
criteria:
  completed: {eq: true}
  collisions: {eq: 0}
  off_lane_steps: {eq: 0}
  lateral_rmse_m: {max: 0.05}
  lateral_max_m: {max: 0.3}

