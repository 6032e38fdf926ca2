// `frenettrack train`: its options; the training is plugin/training.

#include <CLI/CLI.hpp>

#include <memory>

#include "plugin/app/commands.h"
#include "plugin/training/train.h"

namespace ft {

void AddTrainCommand(CLI::App& app, CommandAction& action) {
  auto train = std::make_shared<TrainOptions>();
  CLI::App* cmd = app.add_subcommand("train", "Train a learned controller over road networks");
  cmd->add_option("config", train->config, "Training config (.yaml)")->required();
  cmd->add_option("--out", train->out, "Output folder")->required();
  cmd->add_flag("--resume", train->resume, "Continue from the last checkpoint in --out");
  cmd->add_option("--plant", train->plant, "What moves the ego: kinematic or dynamic (default: the config's plant, else "
                                           "each scenario's ego.plant)")
      ->check(CLI::IsMember({"kinematic", "dynamic"}));
  cmd->add_option("--steps", train->steps, "Step budget (default: the config's steps)")->check(CLI::Range(1LL, 100000000LL));
  cmd->add_option("--egos", train->egos, "Egos exploring at once in one SUMO (default: the config's egos, else 1)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--backend", train->backend,
                  "How the rollouts drive SUMO: libsumo (default; under mpirun in a worker child per rank) or traci "
                  "(a SUMO server); under mpirun rank 0 always uses traci, so every rank survives its SUMO dying")
      ->check(CLI::IsMember({"libsumo", "traci"}));
  cmd->add_flag("--overlap", train->overlap,
                "Learn on a second thread while the next step is collected (default: the config's overlap)");
  cmd->callback([train, &action] { action = [train] { return RunTrain(*train); }; });
}

}  // namespace ft
