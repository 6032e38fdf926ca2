# Regression test: the bundled DDPG + Frenet policy on networks/hairpin (a training net) with the dynamic
# plant it was trained on; run by `frenettrack test scenarios/tests`. Bounds: about twice the previous bundled
# policy's 0.020 / 0.087 m, kept for its successors (0.031 / 0.126 m, then 0.029 / 0.095 m, each chosen with
# these bounds as a rule).
net: ../../networks/hairpin/hairpin.net.xml
routes: [../hairpin.rou.xml]
ego: {route: [e1, e2, e3, e4, e5], depart_pos: 30.0, speed: 12.0, plant: dynamic}
duration: 150
seed: 7
controller: ddpg
criteria:
  completed: {eq: true}
  collisions: {eq: 0}
  off_lane_steps: {eq: 0}
  lateral_rmse_m: {max: 0.04}
  lateral_max_m: {max: 0.15}
