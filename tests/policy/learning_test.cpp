// The learning core without SUMO: gradients against central differences, the small parts' arithmetic,
// DDPG and TD3 on the synthetic lane-keeping task, and checkpoints.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "common/errors.h"
#include "policy/learned/learned_controller.h"
#include "policy/learned/observation.h"
#include "policy/learning/checkpoint_io.h"
#include "policy/learning/train_loop.h"
#include "tests/common/test_util.h"

namespace ft {
namespace {

using MlpD = Mlp<double>;

// Central differences of a scalar loss over every parameter and input, against Backward.
void CheckGradients(MlpD net, const Eigen::MatrixXd& X, const Eigen::MatrixXd& W) {
  // Loss = sum(W .* f(X)): dL/dY = W.
  const auto loss = [&](MlpD& n, const Eigen::MatrixXd& x) { return (W.array() * n.Forward(x).array()).sum(); };
  MlpD::Vector grad = MlpD::Vector::Zero(net.params().size());
  net.Forward(X);
  const Eigen::MatrixXd dX = net.Backward(W, &grad);
  const double h = 1e-6;
  for (Eigen::Index i = 0; i < net.params().size(); ++i) {
    MlpD plus = net, minus = net;
    plus.params()(i) += h;
    minus.params()(i) -= h;
    const double fd = (loss(plus, X) - loss(minus, X)) / (2 * h);
    ASSERT_NEAR(grad(i), fd, 1e-6 * std::max(1.0, std::abs(fd))) << net.Describe() << " param " << i;
  }
  for (Eigen::Index i = 0; i < X.size(); ++i) {
    Eigen::MatrixXd xp = X, xm = X;
    xp.data()[i] += h;
    xm.data()[i] -= h;
    const double fd = (loss(net, xp) - loss(net, xm)) / (2 * h);
    ASSERT_NEAR(dX.data()[i], fd, 1e-6 * std::max(1.0, std::abs(fd))) << net.Describe() << " input " << i;
  }
}

TEST(Mlp, EveryLayerGradientMatchesCentralDifferences) {
  std::mt19937_64 rng(1);
  for (const Activation hidden : {Activation::kRelu, Activation::kTanh, Activation::kLinear}) {
    for (const Activation out : {Activation::kLinear, Activation::kTanh}) {
      MlpD net({3, 5, 4, 2}, {hidden, hidden, out});
      net.Init(rng, 0.5);
      Eigen::MatrixXd X = Eigen::MatrixXd::Random(3, 7), W = Eigen::MatrixXd::Random(2, 7);
      CheckGradients(net, X, W);
    }
  }
}

TEST(Mlp, GradientsAccumulateAndFloatMatchesDouble) {
  std::mt19937_64 rng(2);
  MlpD d({2, 8, 1}, {Activation::kRelu, Activation::kLinear});
  d.Init(rng, 0.5);
  Mlp<float> f({2, 8, 1}, {Activation::kRelu, Activation::kLinear});
  f.params() = d.params().cast<float>();
  const Eigen::MatrixXd X = Eigen::MatrixXd::Random(2, 5);
  EXPECT_LT((f.Forward(X.cast<float>()).cast<double>() - d.Forward(X)).cwiseAbs().maxCoeff(), 1e-5);
  MlpD::Vector g1 = MlpD::Vector::Zero(d.params().size()), g2 = g1;
  d.Forward(X);
  d.Backward(Eigen::MatrixXd::Ones(1, 5), &g1);
  d.Backward(Eigen::MatrixXd::Ones(1, 5), &g2);
  d.Backward(Eigen::MatrixXd::Ones(1, 5), &g2);
  EXPECT_LT((g2 - 2 * g1).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Losses, CriticAndActorGradientsMatchCentralDifferences) {
  // Critic loss mean((Q - y)^2) and actor loss -mean(Q(s, mu(s))) through the critic's input gradient.
  std::mt19937_64 rng(4);
  MlpD actor({3, 6, 2}, {Activation::kRelu, Activation::kTanh}), critic({5, 6, 1}, {Activation::kTanh, Activation::kLinear});
  actor.Init(rng, 0.5);
  critic.Init(rng, 0.5);
  const Eigen::MatrixXd S = Eigen::MatrixXd::Random(3, 4), y = Eigen::MatrixXd::Random(1, 4);
  const auto actor_loss = [&](MlpD& a) {
    Eigen::MatrixXd sa(5, 4);
    sa << S, a.Forward(S);
    return -critic.Forward(sa).mean();
  };
  // Analytic actor gradient, as Ddpg::Update does it.
  Eigen::MatrixXd sa(5, 4);
  sa << S, actor.Forward(S);
  critic.Forward(sa);
  const Eigen::MatrixXd dsa = critic.Backward(Eigen::MatrixXd::Constant(1, 4, -0.25), nullptr);
  MlpD::Vector ga = MlpD::Vector::Zero(actor.params().size());
  actor.Forward(S);
  actor.Backward(dsa.bottomRows(2), &ga);
  for (Eigen::Index i = 0; i < ga.size(); ++i) {
    MlpD p = actor, m = actor;
    p.params()(i) += 1e-6;
    m.params()(i) -= 1e-6;
    ASSERT_NEAR(ga(i), (actor_loss(p) - actor_loss(m)) / 2e-6, 1e-6) << i;
  }
  // Critic MSE.
  const auto critic_loss = [&](MlpD& c) { return (c.Forward(sa) - y).squaredNorm() / 4.0; };
  MlpD::Vector gc = MlpD::Vector::Zero(critic.params().size());
  critic.Backward(0.5 * (critic.Forward(sa) - y), &gc);
  for (Eigen::Index i = 0; i < gc.size(); ++i) {
    MlpD p = critic, m = critic;
    p.params()(i) += 1e-6;
    m.params()(i) -= 1e-6;
    ASSERT_NEAR(gc(i), (critic_loss(p) - critic_loss(m)) / 2e-6, 1e-6) << i;
  }
}

TEST(Components, SoftUpdateArithmetic) {
  Eigen::VectorXf target(3), source(3);
  target << 1.0f, -2.0f, 0.5f;
  source << 3.0f, 2.0f, -0.5f;
  Ddpg::SoftUpdate(source, target, 0.25);
  EXPECT_FLOAT_EQ(target(0), 0.25f * 3.0f + 0.75f * 1.0f);
  EXPECT_FLOAT_EQ(target(1), 0.25f * 2.0f - 0.75f * 2.0f);
  EXPECT_FLOAT_EQ(target(2), -0.25f * 0.5f + 0.75f * 0.5f);
  Ddpg::SoftUpdate(source, target, 1.0);
  EXPECT_EQ(target, source);
}

TEST(Components, ReplayBufferWrapsAround) {
  ReplayBuffer r(4, 1, 1);
  for (int i = 0; i < 6; ++i) {
    r.Add(Eigen::VectorXd::Constant(1, i), Eigen::VectorXf::Constant(1, static_cast<float>(i)), i, Eigen::VectorXd::Constant(1, i + 1), i == 5);
  }
  EXPECT_EQ(r.size(), 4);
  EXPECT_EQ(r.added(), 6);
  EXPECT_EQ(r.head(), 2);
  // Slots 0 and 1 hold transitions 4 and 5; slots 2 and 3 still 2 and 3.
  EXPECT_EQ(r.obs(0, 0), 4.0);
  EXPECT_EQ(r.obs(0, 1), 5.0);
  EXPECT_EQ(r.obs(0, 2), 2.0);
  EXPECT_EQ(r.next_obs(0, 1), 6.0);
  EXPECT_EQ(r.done(1), 1.0f);
  EXPECT_EQ(r.done(0), 0.0f);
}

TEST(Components, NoiseStatistics) {
  Rng rng(9);
  ActionNoise g(ActionNoise::Kind::kGaussian, 1, 0.3, 0.0);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = g.Sample(rng)(0);
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.003);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.3, 0.003);
  // OU: x' = (1 - theta) x + sigma n; stationary variance sigma^2 / (1 - (1 - theta)^2); lag-1 autocorrelation 1 - theta.
  ActionNoise ou(ActionNoise::Kind::kOu, 1, 0.2, 0.15);
  double prev = 0, s2 = 0, cross = 0;
  for (int i = 0; i < 1000; ++i) ou.Sample(rng);
  for (int i = 0; i < n; ++i) {
    const double x = ou.Sample(rng)(0);
    s2 += x * x;
    cross += x * prev;
    prev = x;
  }
  const double var = 0.04 / (1 - 0.85 * 0.85);
  EXPECT_NEAR(s2 / n, var, 0.05 * var);
  EXPECT_NEAR(cross / s2, 0.85, 0.01);
}

TEST(Components, NormalizerMatchesBatchStatistics) {
  Normalizer n(2);
  Eigen::MatrixXd data = Eigen::MatrixXd::Random(2, 1000);
  data.row(0) = data.row(0) * 4.0 + Eigen::RowVectorXd::Constant(1000, 10.0);
  for (int i = 0; i < 1000; ++i) n.Update(data.col(i));
  const Eigen::VectorXd mean = data.rowwise().mean();
  EXPECT_NEAR(n.mean()(0), mean(0), 1e-9);
  const double var0 = (data.row(0).array() - mean(0)).square().sum() / 999.0;
  EXPECT_NEAR(n.m2()(0) / 999.0, var0, 1e-9);
  float out[2];
  n.Apply(Eigen::Vector2d(mean(0) + std::sqrt(var0), mean(1)), out);
  EXPECT_NEAR(out[0], 1.0f, 1e-5);
  EXPECT_NEAR(out[1], 0.0f, 1e-5);
}

DdpgConfig TaskConfig(bool td3) {
  DdpgConfig c = td3 ? DdpgConfig::Td3() : DdpgConfig();
  c.hidden = {64, 64};
  c.batch = 64;
  c.buffer = 20000;
  c.learning_starts = 500;
  c.gamma = 0.95;
  c.reward_scale = 0.1;
  c.noise_sigma = 0.2;
  c.seed = 3;
  return c;
}

// Trains for 10,000 steps, evaluating every 1,000; returns the best evaluation.
double BestWithinBudget(Ddpg& agent) {
  PointMassLane env;
  double best = -1e9;
  for (int round = 0; round < 10; ++round) {
    TrainOffPolicy(agent, env, 1000, 1);
    best = std::max(best, Evaluate(agent, env, 10, 1000));
  }
  return best;
}

TEST(Ddpg, SolvesTheSyntheticTaskDeterministically) {
  // Untrained: about -111; the best linear controller found by grid search: -5.5.
  PointMassLane env;
  Ddpg a(2, 1, TaskConfig(false)), b(2, 1, TaskConfig(false));
  EXPECT_LT(Evaluate(a, env, 10, 1000), -50.0);
  const double best_a = BestWithinBudget(a), best_b = BestWithinBudget(b);
  EXPECT_GT(best_a, -12.0);
  EXPECT_EQ(best_a, best_b);
  EXPECT_EQ(a.actor().params(), b.actor().params());  // bit for bit
}

TEST(Td3, SolvesTheSyntheticTaskDeterministically) {
  Ddpg a(2, 1, TaskConfig(true)), b(2, 1, TaskConfig(true));
  const double best_a = BestWithinBudget(a), best_b = BestWithinBudget(b);
  EXPECT_GT(best_a, -12.0);
  EXPECT_EQ(best_a, best_b);
  EXPECT_EQ(a.actor().params(), b.actor().params());
  EXPECT_EQ(a.updates(), 10000 - 500 + 1);
}

// n point-mass lanes stepped together, as egos in one SUMO: a lane whose episode ended waits a step
// before its next one (as an ego waits for room to enter), and the simulation expires every 300 steps.
class PointMassLanes final : public VectorEnvironment {
 public:
  explicit PointMassLanes(int n) : lanes_(static_cast<size_t>(n)), slots_(static_cast<size_t>(n)) {}
  int size() const override { return static_cast<int>(lanes_.size()); }
  int obs_dim() const override { return 2; }
  int act_dim() const override { return 1; }
  const std::vector<VecSlot>& Reset(std::uint64_t seed) override {
    seed_ = seed * 7919;
    t_ = 0;
    for (size_t i = 0; i < lanes_.size(); ++i) slots_[i] = VecSlot{true, lanes_[i].Reset(seed_++), false, {}};
    return slots_;
  }
  const std::vector<VecSlot>& Step(const std::vector<Eigen::VectorXf>& actions) override {
    ++t_;
    for (size_t i = 0; i < lanes_.size(); ++i) {
      VecSlot& s = slots_[i];
      s.stepped = s.acts;
      if (s.acts) {
        s.step = lanes_[i].Step(actions[i]);
        s.acts = !s.step.terminated && !s.step.truncated;
        s.obs = s.step.obs;
      } else {
        s.obs = lanes_[i].Reset(seed_++);
        s.acts = true;
      }
    }
    return slots_;
  }
  bool expired() const override { return t_ >= 300; }

 private:
  std::vector<PointMassLane> lanes_;
  std::vector<VecSlot> slots_;
  std::uint64_t seed_ = 0;
  int t_ = 0;
};

TEST(Ddpg, SolvesTheSyntheticTaskWithSeveralEgosAtOnceDeterministically) {
  const auto train = [](Ddpg& agent) {
    PointMassLanes lanes(4);
    PointMassLane env;
    VecCursor cursor;
    double best = -1e9;
    long long transitions = 0;
    for (int round = 0; round < 10; ++round) {
      const LoopStats st = TrainOffPolicyVec(agent, lanes, 1000, 1, &cursor);
      EXPECT_GE(st.steps, 1000);
      EXPECT_LE(st.steps, 1003);
      transitions += st.steps;
      best = std::max(best, Evaluate(agent, env, 10, 1000));
    }
    EXPECT_EQ(agent.steps(), transitions);
    return best;
  };
  Ddpg a(2, 1, TaskConfig(false)), b(2, 1, TaskConfig(false));
  const double best_a = train(a), best_b = train(b);
  EXPECT_GT(best_a, -12.0);
  EXPECT_EQ(best_a, best_b);
  EXPECT_EQ(a.actor().params(), b.actor().params());
}

// Learning on a second thread while the next step is collected: every transition is learnt by the end of
// each call, the task is still solved, two runs agree bit for bit, and a run saved and resumed between
// calls (the episodes cut there, as train does) ends where the uninterrupted one does.
TEST(Ddpg, OverlappedLearningSolvesTheTaskDeterministicallyAndResumesExactly) {
  const auto acting = [] {
    DdpgConfig c = TaskConfig(false);
    c.buffer = c.learning_starts = c.batch;
    return c;
  };
  const auto train = [&](Ddpg& agent, int from, int to, bool vec) {
    PointMassLanes lanes(4);
    PointMassLane env, one;
    Ddpg behaviour(2, 1, acting());
    VecCursor vc;
    EpisodeCursor ec;
    double best = -1e9;
    for (int round = from; round < to; ++round) {
      const long long before = agent.steps();
      if (round == 5) {  // a checkpoint's cut
        vc.Cut();
        ec = EpisodeCursor();
      }
      const LoopStats st = vec ? TrainOffPolicyVecOverlapped(agent, behaviour, lanes, 1000, 1, &vc)
                               : TrainOffPolicyOverlapped(agent, behaviour, one, 1000, 1, &ec);
      EXPECT_EQ(agent.steps() - before, st.steps);  // all learnt when the call returns
      best = std::max(best, Evaluate(agent, env, 10, 1000));
    }
    return best;
  };
  for (const bool vec : {false, true}) {
    SCOPED_TRACE(vec ? "four lanes" : "one lane");
    Ddpg a(2, 1, TaskConfig(false)), b(2, 1, TaskConfig(false));
    const double best_a = train(a, 0, 10, vec), best_b = train(b, 0, 10, vec);
    EXPECT_GT(best_a, -12.0);
    EXPECT_EQ(best_a, best_b);
    EXPECT_EQ(a.actor().params(), b.actor().params());
    EXPECT_GT(a.updates(), 9000);

    Ddpg first(2, 1, TaskConfig(false)), resumed(2, 1, TaskConfig(false));
    train(first, 0, 5, vec);
    test::TempDir dir;
    first.Save(dir.path() / "c.ckpt");
    resumed.Load(dir.path() / "c.ckpt");
    train(resumed, 5, 10, vec);
    EXPECT_EQ(resumed.actor().params(), a.actor().params());
    EXPECT_EQ(resumed.steps(), a.steps());
  }
}

TEST(Ddpg, TrainEveryRunsOneUpdatePerThatManyTransitions) {
  DdpgConfig c = TaskConfig(false);
  c.train_every = 4;
  Ddpg agent(2, 1, c);
  PointMassLane env;
  TrainOffPolicy(agent, env, 2000, 1);
  // Updates at the transitions numbered 500 (learning_starts), 504, ..., 2000.
  EXPECT_EQ(agent.updates(), (2000 - 500) / 4 + 1);
}

// The mirror-symmetric actor: the mirror image of any state gets exactly the mirror image of the
// action (so a centred state on a straight gets exactly none), through training, a policy file and a
// checkpoint; it still solves the task; a plain config does not resume a mirrored run.
TEST(Ddpg, MirroredActorIsExactlyAntisymmetricAndSurvivesFiles) {
  DdpgConfig c = TaskConfig(false);
  c.mirror_obs = {-1.0f, -1.0f};  // the point mass's offset and velocity
  c.mirror_act = {-1.0f};
  Ddpg agent(2, 1, c);
  const double best = BestWithinBudget(agent);
  EXPECT_GT(best, -12.0);
  const auto antisymmetric = [](Ddpg& a) {
    EXPECT_EQ(a.Act(Eigen::Vector2d(0.0, 0.0), false)(0), 0.0f);
    for (const Eigen::Vector2d& o : {Eigen::Vector2d(0.3, -0.1), Eigen::Vector2d(-1.7, 0.4), Eigen::Vector2d(5.0, 2.0)}) {
      const float left = a.Act(o, false)(0), right = a.Act(-o, false)(0);
      EXPECT_EQ(left, -right) << o.transpose();
      EXPECT_NE(left, 0.0f) << o.transpose();
    }
  };
  antisymmetric(agent);
  // A plain agent trained the same way has a bias at the centre (what the mirror removes).
  Ddpg plain(2, 1, TaskConfig(false));
  BestWithinBudget(plain);
  EXPECT_NE(plain.Act(Eigen::Vector2d(0.0, 0.0), false)(0), 0.0f);

  test::TempDir dir;
  const auto policy = dir.path() / "m.policy", full = dir.path() / "m.ckpt";
  agent.SavePolicy(policy);
  agent.Save(full);
  for (const auto& file : {policy, full}) {
    auto loaded = Ddpg::FromCheckpoint(file, 2, 1, "ddpg");
    antisymmetric(*loaded);
    EXPECT_EQ(loaded->Act(Eigen::Vector2d(0.3, -0.1), false)(0), agent.Act(Eigen::Vector2d(0.3, -0.1), false)(0));
  }
  Ddpg resumed(2, 1, c);
  resumed.Load(full);
  EXPECT_EQ(resumed.actor().params(), agent.actor().params());
  Ddpg wrong(2, 1, TaskConfig(false));
  try {
    wrong.Load(full);
    ADD_FAILURE() << "a plain config resumed a mirrored run";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a mirror-symmetric actor, expected a plain one"), std::string::npos) << e.what();
  }
  c.mirror_act = {0.5f};
  EXPECT_THROW(c.Validate(), InputError);
}

// A TD3 policy says so: `--controller ddpg` refuses it (it used to load silently as DDPG). Policy files
// tagged ddpg-policy still load as TD3, since TD3 policies were tagged so before.
TEST(Checkpoint, Td3PolicyIsTaggedAndNotLoadedAsDdpg) {
  test::TempDir dir;
  const auto td3 = dir.path() / "td3.policy", ddpg = dir.path() / "ddpg.policy", full = dir.path() / "td3.ckpt";
  Ddpg(2, 1, TaskConfig(true)).SavePolicy(td3);
  Ddpg(2, 1, TaskConfig(false)).SavePolicy(ddpg);
  Ddpg(2, 1, TaskConfig(true)).Save(full);
  EXPECT_NE(Ddpg::FromCheckpoint(td3, 2, 1, "td3"), nullptr);
  EXPECT_NE(Ddpg::FromCheckpoint(td3, 2, 1), nullptr);
  EXPECT_NE(Ddpg::FromCheckpoint(ddpg, 2, 1, "ddpg"), nullptr);
  EXPECT_NE(Ddpg::FromCheckpoint(ddpg, 2, 1, "td3"), nullptr);  // the older tag
  // A policy for a smaller observation (as every policy from before the steering history) names both sizes.
  try {
    Ddpg::FromCheckpoint(ddpg, 6, 1, "ddpg");
    ADD_FAILURE() << "a 2-input policy loaded for 6 inputs";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a policy for 2 observation values, expected 6"), std::string::npos) << e.what();
  }
  for (const auto& file : {td3, full}) {
    try {
      Ddpg::FromCheckpoint(file, 2, 1, "ddpg");
      ADD_FAILURE() << file << " loaded as ddpg";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("a td3 policy, expected a ddpg one"), std::string::npos) << e.what();
    }
  }
}

// A policy says what its actions are a residual on: ddpg_mpc (on mpc_dynamic) and ddpg (on the curvature
// feed-forward) refuse each other's, in policy files and checkpoints; files without the section (every
// policy before it) are on the feed-forward, and a mirrored one keeps its signs beside the base.
TEST(Checkpoint, ResidualBaseIsStoredAndAPolicyIsNotDrivenOnAnother) {
  test::TempDir dir;
  const int n = kFrenetObservationSize;
  DdpgConfig on_mpc = TaskConfig(false), plain = TaskConfig(false);
  on_mpc.base = "mpc_dynamic";
  on_mpc.mirror_obs.assign(static_cast<size_t>(n), 1.0f);
  on_mpc.mirror_obs[0] = -1.0f;
  on_mpc.mirror_act = {-1.0f};
  const auto mpc_policy = dir.path() / "mpc.policy", ff_policy = dir.path() / "ff.policy", mpc_full = dir.path() / "mpc.ckpt";
  Ddpg(n, 1, on_mpc).SavePolicy(mpc_policy);
  Ddpg(n, 1, on_mpc).Save(mpc_full);
  Ddpg(n, 1, plain).SavePolicy(ff_policy);
  for (const auto& file : {mpc_policy, mpc_full}) {
    const auto loaded = Ddpg::FromCheckpoint(file, n, 1, "ddpg");
    EXPECT_EQ(loaded->base(), "mpc_dynamic") << file;
    EXPECT_EQ(loaded->config().mirror_obs, on_mpc.mirror_obs) << file;
  }
  EXPECT_EQ(Ddpg::FromCheckpoint(ff_policy, n, 1, "ddpg")->base(), "");
  const VehicleParams v;
  EXPECT_NO_THROW(LearnedController("ddpg_mpc", mpc_policy.string(), v));
  EXPECT_NO_THROW(LearnedController("ddpg", ff_policy.string(), v));
  const auto refused = [&](const std::string& name, const std::filesystem::path& file, const std::string& says) {
    try {
      LearnedController(name, file.string(), v);
      ADD_FAILURE() << name << " drove " << file;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  refused("ddpg", mpc_policy, "a policy trained as a residual on mpc_dynamic, expected one on feedforward for ddpg");
  refused("ddpg_mpc", ff_policy, "a policy trained as a residual on feedforward, expected one on mpc_dynamic for ddpg_mpc");
  // Resuming a run on another base is refused as well.
  on_mpc.base.clear();
  Ddpg other(n, 1, on_mpc);
  try {
    other.Load(mpc_full);
    ADD_FAILURE() << "a feed-forward run resumed one on mpc_dynamic";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a residual on mpc_dynamic, expected one on feedforward"), std::string::npos) << e.what();
  }
}

TEST(Checkpoint, RoundTripIsBitExactAndResumeContinuesExactly) {
  test::TempDir dir;
  for (const bool td3 : {false, true}) {
    PointMassLane env;
    Ddpg straight(2, 1, TaskConfig(td3));
    TrainOffPolicy(straight, env, 1500, 1);
    const auto file = dir.path() / "agent.ckpt";
    straight.Save(file);
    Ddpg resumed(2, 1, TaskConfig(td3));
    resumed.Load(file);
    EXPECT_EQ(resumed.actor().params(), straight.actor().params());
    EXPECT_EQ(resumed.critic().params(), straight.critic().params());
    EXPECT_EQ(resumed.updates(), straight.updates());
    // Both continue: identical.
    TrainOffPolicy(straight, env, 1200, 1);
    TrainOffPolicy(resumed, env, 1200, 1);
    EXPECT_EQ(resumed.actor().params(), straight.actor().params()) << (td3 ? "td3" : "ddpg");
    EXPECT_EQ(resumed.critic().params(), straight.critic().params());
    // Saving again gives the same bytes.
    const auto again = dir.path() / "again.ckpt";
    straight.Save(again);
    resumed.Save(dir.path() / "resumed.ckpt");
    std::ifstream x(again, std::ios::binary), y(dir.path() / "resumed.ckpt", std::ios::binary);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(x), {}), std::string(std::istreambuf_iterator<char>(y), {}));
  }
}

void ExpectLoadError(const std::filesystem::path& file, const DdpgConfig& c, int obs, const std::string& needle) {
  Ddpg agent(obs, 1, c);
  const Eigen::VectorXf before = agent.actor().params();
  try {
    agent.Load(file);
    FAIL() << "loaded: " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(agent.actor().params(), before);  // nothing half-loaded
}

TEST(Checkpoint, BadFilesAreClearErrors) {
  test::TempDir dir;
  PointMassLane env;
  Ddpg agent(2, 1, TaskConfig(false));
  TrainOffPolicy(agent, env, 600, 1);
  const auto good = dir.path() / "good.ckpt";
  agent.Save(good);
  std::ifstream in(good, std::ios::binary);
  const std::string bytes(std::istreambuf_iterator<char>(in), {});

  dir.Write("truncated.ckpt", bytes.substr(0, bytes.size() / 2));
  ExpectLoadError(dir.path() / "truncated.ckpt", TaskConfig(false), 2, "checksum mismatch");
  std::string flipped = bytes;
  flipped[flipped.size() / 3] ^= 0x10;
  dir.Write("flipped.ckpt", flipped);
  ExpectLoadError(dir.path() / "flipped.ckpt", TaskConfig(false), 2, "checksum mismatch");
  dir.Write("text.ckpt", "hello");
  ExpectLoadError(dir.path() / "text.ckpt", TaskConfig(false), 2, "not a FrenetTrack checkpoint");
  ExpectLoadError(dir.path() / "missing.ckpt", TaskConfig(false), 2, "not found");
  // Another version: patch the version field and re-seal the checksum.
  std::string v2 = bytes.substr(0, bytes.size() - 8);
  v2[8] = 2;
  const std::uint64_t sum = Fnv1a(v2.data(), v2.size());
  v2.append(reinterpret_cast<const char*>(&sum), 8);
  dir.Write("v2.ckpt", v2);
  ExpectLoadError(dir.path() / "v2.ckpt", TaskConfig(false), 2, "format version 2");
  DdpgConfig wide = TaskConfig(false);
  wide.hidden = {128, 128};
  ExpectLoadError(good, wide, 2, "actor architecture 2-64-64-1");
  ExpectLoadError(good, TaskConfig(true), 2, "algorithm ddpg, expected td3");
  ExpectLoadError(good, TaskConfig(false), 3, "actor architecture");
}

TEST(DdpgConfig, ValidationNamesTheKey) {
  DdpgConfig c;
  c.tau = 0.0;
  EXPECT_THROW(c.Validate(), InputError);
  try {
    c.Validate();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tau: expected a number in (0, 1]"), std::string::npos);
  }
  c = DdpgConfig();
  c.noise = "pink";
  EXPECT_THROW(c.Validate(), InputError);
  c = DdpgConfig();
  c.learning_starts = 10;
  EXPECT_THROW(c.Validate(), InputError);
}

}  // namespace
}  // namespace ft

#include "policy/learning/ppo.h"

namespace ft {
namespace {

TEST(Ppo, PolicyLossGradientMatchesCentralDifferences) {
  Rng rng(11);
  const int d = 2, n = 6;
  Eigen::MatrixXd mean(d, n), action(d, n);
  Eigen::VectorXd log_std(d), logp_old(n), adv(n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < d; ++i) {
      mean(i, j) = rng.Normal() * 0.3;
      action(i, j) = mean(i, j) + 0.4 * rng.Normal();
    }
    adv(j) = rng.Normal();
  }
  log_std << -0.6, -0.9;
  // Old log-probs near the current ones so some ratios sit inside the clip range and some outside.
  Eigen::MatrixXd dm;
  Eigen::VectorXd ds;
  for (int j = 0; j < n; ++j) {
    const Eigen::VectorXd diff = action.col(j) - mean.col(j);
    const double lp = -0.5 * (diff.array().square() * (-2 * log_std).array().exp()).sum() - log_std.sum() -
                      0.5 * 1.8378770664093453 * d;
    logp_old(j) = lp + (j % 3 == 0 ? 0.5 : 0.03 * rng.Normal());
  }
  PpoPolicyLoss<double>(mean, log_std, action, logp_old, adv, 0.2, 0.01, &dm, &ds);
  const double h = 1e-6;
  Eigen::MatrixXd m1, m2;
  Eigen::VectorXd s1, s2;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < d; ++i) {
      Eigen::MatrixXd p = mean, q = mean;
      p(i, j) += h;
      q(i, j) -= h;
      const double fd = (PpoPolicyLoss<double>(p, log_std, action, logp_old, adv, 0.2, 0.01, &m1, &s1) -
                         PpoPolicyLoss<double>(q, log_std, action, logp_old, adv, 0.2, 0.01, &m2, &s2)) / (2 * h);
      ASSERT_NEAR(dm(i, j), fd, 1e-6) << i << "," << j;
    }
  }
  for (int i = 0; i < d; ++i) {
    Eigen::VectorXd p = log_std, q = log_std;
    p(i) += h;
    q(i) -= h;
    const double fd = (PpoPolicyLoss<double>(mean, p, action, logp_old, adv, 0.2, 0.01, &m1, &s1) -
                       PpoPolicyLoss<double>(mean, q, action, logp_old, adv, 0.2, 0.01, &m2, &s2)) / (2 * h);
    ASSERT_NEAR(ds(i), fd, 1e-6) << i;
  }
}

TEST(Ppo, GaeStopsAtTerminationButBootstrapsTruncation) {
  // Two one-step episodes: the first terminates, the second is truncated with next value 10.
  std::vector<double> adv;
  Gae({1.0, 1.0}, {0.5, 0.5}, {99.0, 10.0}, {true, false}, {true, true}, 0.9, 0.95, &adv);
  EXPECT_DOUBLE_EQ(adv[0], 1.0 - 0.5);              // no bootstrap through termination
  EXPECT_DOUBLE_EQ(adv[1], 1.0 + 0.9 * 10.0 - 0.5);  // bootstraps from the real last observation
  // Within an episode: A_t = delta_t + gamma lambda A_{t+1}.
  Gae({1.0, 2.0}, {0.0, 1.0}, {1.0, 3.0}, {false, false}, {false, true}, 0.9, 0.5, &adv);
  const double d1 = 2.0 + 0.9 * 3.0 - 1.0, d0 = 1.0 + 0.9 * 1.0 - 0.0;
  EXPECT_DOUBLE_EQ(adv[1], d1);
  EXPECT_DOUBLE_EQ(adv[0], d0 + 0.9 * 0.5 * d1);
}

PpoConfig PpoTask() {
  PpoConfig c;
  c.rollout = 1000;
  c.lr = 1e-3;
  c.gamma = 0.95;
  c.seed = 3;
  return c;
}

double EvalPpo(Ppo& p) {
  PointMassLane env;
  double total = 0;
  for (int e = 0; e < 10; ++e) {
    Eigen::VectorXd o = env.Reset(1000 + static_cast<std::uint64_t>(e));
    for (;;) {
      const EnvStep s = env.Step(p.Act(o));
      total += s.reward;
      o = s.obs;
      if (s.terminated || s.truncated) break;
    }
  }
  return total / 10;
}

TEST(Ppo, SolvesTheSyntheticTaskDeterministically) {
  PointMassLane env_a, env_b;
  Ppo a(2, 1, PpoTask()), b(2, 1, PpoTask());
  EXPECT_LT(EvalPpo(a), -50.0);
  for (int i = 0; i < 20; ++i) {
    a.Iterate(env_a, 1);
    b.Iterate(env_b, 1);
  }
  EXPECT_GT(EvalPpo(a), -8.0);  // best linear controller: -5.5
  EXPECT_EQ(a.policy().params(), b.policy().params());
  EXPECT_EQ(a.log_std(), b.log_std());
}

TEST(Ppo, CheckpointResumeContinuesExactly) {
  test::TempDir dir;
  PointMassLane env;
  Ppo straight(2, 1, PpoTask());
  for (int i = 0; i < 3; ++i) straight.Iterate(env, 1);
  straight.Save(dir.path() / "ppo.ckpt");
  Ppo resumed(2, 1, PpoTask());
  resumed.Load(dir.path() / "ppo.ckpt");
  for (int i = 0; i < 2; ++i) {
    straight.Iterate(env, 1);
    resumed.Iterate(env, 1);
  }
  EXPECT_EQ(resumed.policy().params(), straight.policy().params());
  EXPECT_EQ(resumed.steps(), straight.steps());
  // A DDPG checkpoint is not a PPO one.
  Ddpg other(2, 1, TaskConfig(false));
  other.Save(dir.path() / "ddpg.ckpt");
  try {
    resumed.Load(dir.path() / "ddpg.ckpt");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("algorithm ddpg, expected ppo"), std::string::npos) << e.what();
  }
  PpoConfig bad = PpoTask();
  bad.clip = 1.5;
  EXPECT_THROW(bad.Validate(), InputError);
}

}  // namespace
}  // namespace ft

namespace ft {
namespace {

// Parallel PPO (train under mpirun): a share collected by a rank that only acts, sent as numbers and
// learnt from, is the same as the learner's collecting it itself.
TEST(Ppo, SharesFromOtherRanksLearnLikeTheLearnersOwn) {
  PointMassLane env;
  Ppo learner(2, 1, PpoTask()), worker(2, 1, PpoTask()), reference(2, 1, PpoTask());
  learner.Iterate(env, 1);
  reference.Iterate(env, 1);
  // The worker gets the learner's acting state, collects 100 steps and sends them.
  const Eigen::VectorXd state = learner.BehaviourState();
  worker.SetBehaviourState(state);
  EXPECT_EQ(worker.BehaviourState(), state);
  std::uint64_t worker_episodes = 0;
  worker.Reseed(77);
  const PpoRollout sent = worker.Collect(env, 500, 100, &worker_episodes);
  const PpoRollout received = UnpackRollout(PackRollout(sent), 2, 1);
  ASSERT_EQ(received.obs.size(), 100u);
  EXPECT_EQ(received.act, sent.act);
  EXPECT_EQ(received.logp, sent.logp);
  EXPECT_EQ(received.values, sent.values);
  EXPECT_EQ(received.ended, sent.ended);
  EXPECT_TRUE(received.ended.back());
  // Whole-share learning = one iteration of the same steps on one agent that collected them itself.
  const long long before = learner.steps();
  std::vector<PpoRollout> parts{learner.Collect(env, 1, 150), received};
  learner.Learn(parts);
  EXPECT_EQ(learner.steps(), before + 250);
  EXPECT_NE(learner.policy().params(), reference.policy().params());
  EXPECT_THROW(UnpackRollout(std::vector<double>(7, 0.0), 2, 1), RuntimeFailure);
  // A single own share through Learn is exactly Iterate.
  Ppo a(2, 1, PpoTask()), b(2, 1, PpoTask());
  a.Iterate(env, 3);
  std::vector<PpoRollout> own{b.Collect(env, 3, PpoTask().rollout)};
  b.Learn(own);
  EXPECT_EQ(a.policy().params(), b.policy().params());
  EXPECT_EQ(a.log_std(), b.log_std());
}

}  // namespace
}  // namespace ft

namespace ft {
namespace {

// A task that never fails and counts its resets: the time limit at 300 steps is its only end.
class CountingTask : public Environment {
 public:
  int obs_dim() const override { return 2; }
  int act_dim() const override { return 1; }
  Eigen::VectorXd Reset(std::uint64_t seed) override {
    ++resets;
    t = 0;
    return Eigen::Vector2d(static_cast<double>(seed % 7) / 7.0, 0.0);
  }
  EnvStep Step(const Eigen::VectorXf& action) override {
    EnvStep s;
    s.obs = Eigen::Vector2d(std::sin(0.1 * ++t), action(0));
    s.reward = -std::abs(static_cast<double>(action(0)));
    s.truncated = t >= 300;
    if (s.truncated) ++ended;
    return s;
  }
  int resets = 0, ended = 0, t = 0;
};

// Training in rounds shorter than an episode used to start a fresh episode every round, so episodes
// longer than a round never reached their end. With the cursor they go on; Cut() ends one on purpose.
TEST(TrainLoop, EpisodesGoOnAcrossRoundsWithACursor) {
  CountingTask env;
  Ddpg agent(2, 1, TaskConfig(false));
  EpisodeCursor cursor;
  for (int round = 0; round < 6; ++round) TrainOffPolicy(agent, env, 100, 1, &cursor);
  EXPECT_EQ(env.resets, 2);  // 600 steps: two whole episodes, the second ended at the last step
  EXPECT_EQ(env.ended, 2);
  EXPECT_FALSE(cursor.running);
  TrainOffPolicy(agent, env, 50, 1, &cursor);
  cursor.Cut();
  TrainOffPolicy(agent, env, 50, 1, &cursor);
  EXPECT_EQ(env.resets, 4);
  EXPECT_EQ(env.ended, 2);  // the cut one did not end by itself
  // Without a cursor each call starts afresh, as before.
  CountingTask fresh;
  for (int round = 0; round < 6; ++round) TrainOffPolicy(agent, fresh, 100, 1);
  EXPECT_EQ(fresh.resets, 6);
  EXPECT_EQ(fresh.ended, 0);

  CountingTask ppo_env;
  PpoConfig c = PpoTask();
  c.rollout = 100;
  Ppo ppo(2, 1, c);
  EpisodeCursor ppo_cursor;
  for (int i = 0; i < 6; ++i) ppo.Iterate(ppo_env, 1, &ppo_cursor);
  EXPECT_EQ(ppo_env.resets, 2);
  EXPECT_EQ(ppo_env.ended, 2);
  EXPECT_EQ(ppo.episodes(), 2u);
}

// The log-probabilities PPO collects are those of the policy on the normalised observation it acted on;
// the update must see the same inputs. It used to update the normaliser while collecting and normalise
// the minibatches with the statistics after it, so the first ratio was not 1. Now the statistics hold
// still through a rollout and its update: the mean the policy gives each collected observation after
// collecting is the one it acted with.
TEST(Ppo, CollectsAndLearnsOnTheSameNormalisation) {
  PointMassLane env;
  Ppo ppo(2, 1, PpoTask());
  ppo.Iterate(env, 1);  // statistics from a first rollout
  const Eigen::VectorXd before = ppo.BehaviourState();
  const PpoRollout r = ppo.Collect(env, 9, 300);
  const float log_std = ppo.log_std()(0);
  for (size_t t = 0; t < r.obs.size(); ++t) {
    const float mean = ppo.Act(r.obs[t])(0);
    ASSERT_LT(std::abs(mean), 1.0f) << "clipped: the check needs the raw mean";
    const double z = (r.act(0, static_cast<Eigen::Index>(t)) - mean) / std::exp(log_std);
    const double logp = -0.5 * z * z - log_std - 0.5 * 1.8378770664093453;
    ASSERT_NEAR(logp, r.logp(static_cast<Eigen::Index>(t)), 1e-4) << "step " << t;
  }
  EXPECT_EQ(ppo.BehaviourState(), before);  // collecting changed nothing the update uses
  std::vector<PpoRollout> parts{r};
  ppo.Learn(parts);
  EXPECT_NE(ppo.BehaviourState().tail(5), before.tail(5));  // the normaliser learnt of the rollout after it
}

}  // namespace
}  // namespace ft
