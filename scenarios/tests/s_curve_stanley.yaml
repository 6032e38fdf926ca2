# Regression test: stanley on networks/s_curve (default's traffic); run by `frenettrack test scenarios/tests`.
net: ../../networks/s_curve/s_curve.net.xml
routes: [../s_curve.rou.xml]
ego: {route: [e1, e2, e3, e4], depart_pos: 40.0, speed: 15.0, plant: kinematic}   # the classic controllers' own model: the criteria are set for it
duration: 120
seed: 42
controller: stanley
criteria:
  completed: {eq: true}
  collisions: {eq: 0}
  off_lane_steps: {eq: 0}
  lateral_rmse_m: {max: 0.15}
  lateral_max_m: {max: 0.35}

