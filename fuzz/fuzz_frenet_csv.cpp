// The CSV input of `frenettrack frenet`, against the default scenario's route. The first byte picks the
// direction (forward x,y[,heading,v,a] or inverse s,l[,l_prime]). Converts or raises InputError.
#include <sstream>
#include <string>

#include "fuzz/fuzz_util.h"
#include "plugin/app/frenet_csv.h"
#include "policy/common/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  static const ft::FrenetCsvReference reference(ft::fuzz::Workspace() / "scenarios/default.yaml");
  if (size < 1) return 0;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data + 1), size - 1));
  long rows = 0;
  try {
    (void)ft::ConvertFrenetRows(reference, in, "fuzz.csv", (data[0] & 1) != 0, &rows);
  } catch (const ft::InputError&) {
  }
  return 0;
}
