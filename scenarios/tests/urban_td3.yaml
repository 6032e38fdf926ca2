# Regression test: the bundled TD3 + Frenet policy on networks/urban (its validation net) with the dynamic
# plant; run by `frenettrack test scenarios/tests`. Bounds: about twice the measured 0.030 / 0.123 m.
net: ../../networks/urban/urban.net.xml
routes: [../urban.rou.xml]
ego: {route: [j00_j10, j10_j20, j20_j21, j21_j22, j22_j12, j12_j02, j02_j01, j01_j00], depart_pos: 20.0, speed: 11.0, plant: dynamic}
duration: 150
seed: 5
controller: td3
criteria:
  completed: {eq: true}
  collisions: {eq: 0}
  off_lane_steps: {eq: 0}
  lateral_rmse_m: {max: 0.06}
  lateral_max_m: {max: 0.25}
