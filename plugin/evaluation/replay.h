#pragma once
// `frenettrack replay DIR [--gui] [--screenshots DIR] [--screenshot-every N]`: re-runs a recording's
// scenario with its seed and puts the ego where the recording has it, step by step, with the same SUMO
// calls as the original run. Headless, it checks that the background traffic reproduces the recorded
// FCD and that the ego sits where it was recorded; with --gui it shows the run in sumo-gui (libtraci):
// the reference line drawn, the camera on the ego, the ego coloured by its lateral error.

#include <string>

namespace ft {

struct ReplayOptions {
  std::string dir;
  bool gui = false;
  std::string screenshots;  ///< folder for PNGs ("" = none)
  int screenshot_every = 10;
  int width = 800, height = 600;
};

/// Returns 0 when the replay reproduced the recording, 1 when it diverged.
int RunReplay(const ReplayOptions& options);

}  // namespace ft
