#include <cstdio>

#include "common/errors.h"
#include "plugin/app/bench.h"

namespace ft {

nlohmann::json RunJsonCommand(const std::string& command, const std::string& what) {
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) throw RuntimeFailure(what + ": could not run " + command);
  std::string text;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe) != nullptr) text += buf;
  const int status = ::pclose(pipe);
  const auto brace = text.rfind('{');
  if (status != 0 || brace == std::string::npos) {
    throw RuntimeFailure(what + ": " + command + " failed (status " + std::to_string(status) + ")");
  }
  try {
    return nlohmann::json::parse(text.substr(brace));
  } catch (const std::exception& e) {
    throw RuntimeFailure(what + ": " + command + " printed no JSON object: " + e.what());
  }
}

}  // namespace ft
