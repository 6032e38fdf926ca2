# Regression test: pure_pursuit on networks/hairpin (hairpin's traffic); run by `frenettrack test scenarios/tests`.
net: ../../networks/hairpin/hairpin.net.xml
routes: [../hairpin.rou.xml]
ego: {route: [e1, e2, e3, e4, e5], depart_pos: 30.0, speed: 12.0, plant: kinematic}   # the classic controllers' own model: the criteria are set for it
duration: 150
seed: 7
controller: pure_pursuit
criteria:
  completed: {eq: true}
  collisions: {eq: 0}
  off_lane_steps: {eq: 0}
  lateral_rmse_m: {max: 0.08}
  lateral_max_m: {max: 0.2}
  min_ttc_s: {min: 2.0}
