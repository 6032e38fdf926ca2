#pragma once
// Strict reading of one YAML mapping: every key read is checked for type and range, and Finish() rejects
// any key that was not read. Errors are one line: "<file>: <key.path>: expected <what>, got <value>".

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace ft {

class YamlMap {
 public:
  /// `prefix` is the key path of `node` ("" at the top, "ego" below it).
  /// @throws InputError when `node` is not a mapping.
  YamlMap(const YAML::Node& node, std::string file, std::string prefix);

  /// Loads `path` and wraps its top-level mapping. @throws InputError on a missing or unparsable file.
  static YamlMap LoadFile(const std::filesystem::path& path);

  bool Has(const std::string& key) const;
  /// True when `key` is present and holds a mapping (for keys that take a list or a mapping).
  bool IsMap(const std::string& key) const;
  /// The mapping's keys in file order (they still count as unread until read).
  std::vector<std::string> Keys() const;
  std::optional<double> Number(const std::string& key, double min, double max);
  std::optional<long long> Integer(const std::string& key, long long min, long long max);
  std::optional<bool> Bool(const std::string& key);
  std::optional<std::string> String(const std::string& key);
  std::optional<std::vector<std::string>> StringList(const std::string& key);
  /// A nested mapping; its keys are checked when its own Finish() runs.
  std::optional<YamlMap> Map(const std::string& key);
  /// A list of mappings ("key[i]" in messages). @throws InputError when it is not a non-empty list of them.
  std::optional<std::vector<YamlMap>> MapList(const std::string& key);
  /// True when `key` is present and holds a list.
  bool IsList(const std::string& key) const;

  /// @throws InputError naming the first key that was never read.
  void Finish() const;

  /// "<file>: <prefix.key>" for messages about a key's meaning (not its type).
  std::string Where(const std::string& key) const;
  const std::string& file() const { return file_; }

 private:
  YAML::Node Get(const std::string& key);
  [[noreturn]] void Fail(const std::string& key, const std::string& expected, const YAML::Node& got) const;

  YAML::Node node_;
  std::string file_;
  std::string prefix_;
  std::set<std::string> read_;
};

}  // namespace ft
