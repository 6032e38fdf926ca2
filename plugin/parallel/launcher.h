#pragma once
// What the environment says about an MPI launcher, read the same way with or without MPI in the build.

#include <cstdlib>
#include <string>

namespace ft {

inline constexpr int kNotLaunched = -1;
inline constexpr int kUnknownSize = 0;

/// The number of ranks mpirun (or another launcher) started, kUnknownSize when a launcher is there but
/// does not say, kNotLaunched for a plain process. Open MPI sets OMPI_COMM_WORLD_SIZE; PMIx/Hydra
/// launchers set PMIX_RANK or PMI_SIZE.
inline int LauncherWorldSize() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    if (const char* text = std::getenv(v)) {
      try {
        return std::stoi(text);
      } catch (const std::exception&) {
        return kUnknownSize;
      }
    }
  }
  return std::getenv("PMIX_RANK") ? kUnknownSize : kNotLaunched;
}

}  // namespace ft
