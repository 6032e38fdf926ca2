# Training config for the bundled DDPG residual on mpc_dynamic: frenettrack train policy/models/train_ddpg_mpc.yaml --out DIR
algorithm: ddpg_mpc
scenarios: [../../scenarios/default.yaml, ../../scenarios/hairpin.yaml, ../../scenarios/ring.yaml, ../../scenarios/highway.yaml,
            ../../scenarios/city_a.yaml, ../../scenarios/city_b.yaml]
eval_scenarios: [../../scenarios/urban.yaml, ../../scenarios/geo_road.yaml, ../../scenarios/city_c.yaml]
# Never trained, tuned or selected on (train refuses a net shared between the splits): the results in docs/benchmark.md.
test_scenarios: [../../scenarios/mountain.yaml, ../../scenarios/overpass.yaml, ../../scenarios/corpus/acosta.yaml,
                 ../../scenarios/corpus/pasubio.yaml, ../../scenarios/corpus/joined.yaml, ../../scenarios/corpus/osm_town.yaml]
plant: dynamic
steps: 120000  # validation stopped improving after about 60,000 (docs/training.md)
seed: 3  # the bundled DDPG's config but for the algorithm, the residual's range and the budget
checkpoint_every: 20000
eval_every: 20000
randomize: {speed: [2, 20], lag: [0.1, 0.3], delay: [0.05, 0.2], slow_share: 0.5}  # desired speeds from 2 m/s; half the episodes at the slowest actuator (docs/benchmark.md, how the bundled DDPG config was chosen)
ddpg: {hidden: [64, 64], batch: 128, buffer: 200000, learning_starts: 2000, gamma: 0.98, noise_sigma: 0.1, reward_scale: 0.1,
       mirror: true, residual_range: 0.005}  # the mirror-symmetric actor; +-0.005 rad on the MPC's command (docs/training.md)
eval: {speeds: [10, 20], slowest_actuator: true}  # the validation that chooses best.ckpt (docs/training.md)
reward: {lateral: 6, steer_rate: 1.0}  # 6x the default weight on |l|, 10x on the steering rate (docs/benchmark.md, how the bundled DDPG config was chosen)
