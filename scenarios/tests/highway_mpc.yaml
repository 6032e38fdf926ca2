# Regression test: mpc on networks/highway (highway's traffic); run by `frenettrack test scenarios/tests`.
net: ../../networks/highway/highway.net.xml
routes: [../highway.rou.xml]
ego: {route: [ramp, h2, h3], depart_pos: 10.0, speed: 25.0, plant: kinematic}   # the classic controllers' own model: the criteria are set for it
duration: 90
seed: 3
controller: mpc
criteria:
  completed: {eq: true}
  collisions: {eq: 0}
  off_lane_steps: {eq: 0}
  lateral_rmse_m: {max: 0.02}
  lateral_max_m: {max: 0.05}

