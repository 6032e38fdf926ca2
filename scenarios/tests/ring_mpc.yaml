# Regression test: mpc on networks/ring (ring's traffic); run by `frenettrack test scenarios/tests`.
net: ../../networks/ring/ring.net.xml
routes: [../ring.rou.xml]
ego: {route: [e1, e2, e3, e4, e1], lane: 1, depart_pos: 60.0, speed: 18.0, plant: kinematic}   # the classic controllers' own model: the criteria are set for it
duration: 120
seed: 11
controller: mpc
criteria:
  completed: {eq: true}
  collisions: {eq: 0}
  off_lane_steps: {eq: 0}
  lateral_rmse_m: {max: 0.02}
  lateral_max_m: {max: 0.05}
  mean_speed_mps: {min: 15.0}
