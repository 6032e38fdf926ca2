#include "plugin/scenario/yaml_reader.h"

#include <cmath>

#include "common/errors.h"
#include "common/format.h"

namespace ft {
namespace {

std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsMap()) return "a mapping";
  if (node.IsSequence()) return "a list";
  return "'" + node.Scalar() + "'";
}

// YAML plain scalars such as "yes"/"true"/".nan" have their own meaning; we accept the usual spellings.
bool ParseDouble(const std::string& text, double* out) {
  if (text == ".nan" || text == ".NaN" || text == ".NAN") {
    *out = NAN;
    return true;
  }
  if (text == ".inf" || text == "+.inf" || text == ".Inf") {
    *out = INFINITY;
    return true;
  }
  if (text == "-.inf" || text == "-.Inf") {
    *out = -INFINITY;
    return true;
  }
  try {
    size_t used = 0;
    *out = std::stod(text, &used);
    return used == text.size() && !text.empty();
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

YamlMap::YamlMap(const YAML::Node& node, std::string file, std::string prefix)
    : node_(node), file_(std::move(file)), prefix_(std::move(prefix)) {
  if (!node_.IsMap()) {
    const std::string where = prefix_.empty() ? file_ : file_ + ": " + prefix_;
    throw InputError(where + ": expected a mapping of keys, got " + Describe(node_));
  }
  // Keys must be plain words: a sequence or mapping as a key ({[1, 2]: x}) has no name to check.
  for (const auto& entry : node_) {
    if (!entry.first.IsScalar()) {
      const std::string where = prefix_.empty() ? file_ : file_ + ": " + prefix_;
      throw InputError(where + ": line " + std::to_string(entry.first.Mark().line + 1) + ": expected a key name, got " +
                       Describe(entry.first));
    }
  }
}

YamlMap YamlMap::LoadFile(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(file + ": file not found");
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw InputError(file + ": not valid YAML: " + e.msg + " (line " + std::to_string(e.mark.line + 1) + ")");
  }
  return YamlMap(root, file, "");
}

std::string YamlMap::Where(const std::string& key) const {
  return file_ + ": " + (prefix_.empty() ? key : prefix_ + "." + key);
}

bool YamlMap::Has(const std::string& key) const {
  const YAML::Node& const_node = node_;
  return const_node[key].IsDefined();
}

bool YamlMap::IsMap(const std::string& key) const {
  const YAML::Node& const_node = node_;
  const YAML::Node value = const_node[key];
  return value.IsDefined() && value.IsMap();
}

std::vector<std::string> YamlMap::Keys() const {
  std::vector<std::string> keys;
  for (const auto& entry : node_) keys.push_back(entry.first.as<std::string>());
  return keys;
}

YAML::Node YamlMap::Get(const std::string& key) {
  read_.insert(key);
  const YAML::Node& const_node = node_;  // const access does not insert the key
  return const_node[key];
}

void YamlMap::Fail(const std::string& key, const std::string& expected, const YAML::Node& got) const {
  throw InputError(Where(key) + ": expected " + expected + ", got " + Describe(got));
}

std::optional<double> YamlMap::Number(const std::string& key, double min, double max) {
  const YAML::Node value = Get(key);
  if (!value.IsDefined()) return std::nullopt;
  const std::string expected = "a number in [" + Num(min) + ", " + Num(max) + "]";
  double number = 0.0;
  if (!value.IsScalar() || !ParseDouble(value.Scalar(), &number) || !std::isfinite(number) || number < min ||
      number > max) {
    Fail(key, expected, value);
  }
  return number;
}

std::optional<long long> YamlMap::Integer(const std::string& key, long long min, long long max) {
  const YAML::Node value = Get(key);
  if (!value.IsDefined()) return std::nullopt;
  const std::string expected = "a whole number in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  if (!value.IsScalar()) Fail(key, expected, value);
  try {
    size_t used = 0;
    const std::string& text = value.Scalar();
    const long long number = std::stoll(text, &used);
    if (used != text.size() || number < min || number > max) Fail(key, expected, value);
    return number;
  } catch (const std::logic_error&) {
    Fail(key, expected, value);
  }
}

std::optional<bool> YamlMap::Bool(const std::string& key) {
  const YAML::Node value = Get(key);
  if (!value.IsDefined()) return std::nullopt;
  if (value.IsScalar()) {
    const std::string& text = value.Scalar();
    if (text == "true") return true;
    if (text == "false") return false;
  }
  Fail(key, "true or false", value);
}

std::optional<std::string> YamlMap::String(const std::string& key) {
  const YAML::Node value = Get(key);
  if (!value.IsDefined()) return std::nullopt;
  if (!value.IsScalar() || value.Scalar().empty()) Fail(key, "a non-empty string", value);
  return value.Scalar();
}

std::optional<std::vector<std::string>> YamlMap::StringList(const std::string& key) {
  const YAML::Node value = Get(key);
  if (!value.IsDefined()) return std::nullopt;
  if (!value.IsSequence()) Fail(key, "a list of strings", value);
  std::vector<std::string> items;
  for (size_t i = 0; i < value.size(); ++i) {
    const YAML::Node item = value[i];
    if (!item.IsScalar() || item.Scalar().empty()) {
      Fail(key + "[" + std::to_string(i) + "]", "a non-empty string", item);
    }
    items.push_back(item.Scalar());
  }
  return items;
}

std::optional<YamlMap> YamlMap::Map(const std::string& key) {
  const YAML::Node value = Get(key);
  if (!value.IsDefined()) return std::nullopt;
  return YamlMap(value, file_, prefix_.empty() ? key : prefix_ + "." + key);
}

std::optional<std::vector<YamlMap>> YamlMap::MapList(const std::string& key) {
  const YAML::Node value = Get(key);
  if (!value.IsDefined()) return std::nullopt;
  if (!value.IsSequence() || value.size() == 0) Fail(key, "a non-empty list of mappings", value);
  std::vector<YamlMap> out;
  const std::string path = prefix_.empty() ? key : prefix_ + "." + key;
  for (size_t i = 0; i < value.size(); ++i) {
    if (!value[i].IsMap()) Fail(key + "[" + std::to_string(i) + "]", "a mapping", value[i]);
    out.emplace_back(value[i], file_, path + "[" + std::to_string(i) + "]");
  }
  return out;
}

bool YamlMap::IsList(const std::string& key) const {
  const YAML::Node& const_node = node_;
  const YAML::Node value = const_node[key];
  return value.IsDefined() && value.IsSequence();
}

void YamlMap::Finish() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.as<std::string>();
    if (read_.count(key) == 0) {
      std::string known;
      for (const std::string& k : read_) known += (known.empty() ? "" : ", ") + k;
      throw InputError(Where(key) + ": unknown key (known here: " + known + ")");
    }
  }
}

}  // namespace ft
