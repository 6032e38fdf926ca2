# The bundled default scenario: the ego drives the whole S-curve road among traffic.
net: ../networks/s_curve/s_curve.net.xml
routes: [s_curve.rou.xml]
ego:
  plant: dynamic        # saturating tyres; the bundled policies are trained on it
  route: [e1, e2, e3, e4]
  lane: 0
  depart_pos: 40.0      # m along e1 (front bumper)
  speed: 15.0           # m/s, desired
  actuator: {lag: 0.2, delay: 0.1}   # s
step_length: 0.1        # s
duration: 120           # s; the episode ends earlier when the ego reaches the end of e4
seed: 42
