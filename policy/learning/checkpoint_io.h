#pragma once
// The checkpoint container: "FTCKPT" magic, format version, a payload of tagged fields, and a 64-bit
// FNV-1a checksum of everything before it. Readers check every length against the bytes left, so a
// truncated, corrupt or foreign file is a clear InputError naming the file, never a crash.

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace ft {

constexpr std::uint32_t kCheckpointVersion = 1;

class ByteWriter {
 public:
  /// `reserve`: the bytes expected, so a large checkpoint is built without regrowing (and copying) its buffer.
  explicit ByteWriter(size_t reserve = 0);
  void U64(std::uint64_t v);
  void F64(double v);
  void Str(const std::string& s);
  void Floats(const Eigen::VectorXf& v);
  void FloatsM(const Eigen::MatrixXf& m);
  void Doubles(const Eigen::VectorXd& v);
  void DoublesM(const Eigen::MatrixXd& m);
  /// Header + payload + checksum, written atomically.
  void Save(const std::filesystem::path& path);

 private:
  void Raw(const void* p, size_t n) { data_.append(static_cast<const char*>(p), n); }
  std::string data_;  ///< header, then the payload
};

class ByteReader {
 public:
  /// Reads and verifies `path`: magic, version, checksum. @throws InputError.
  explicit ByteReader(const std::filesystem::path& path);
  std::uint64_t U64(const char* what);
  double F64(const char* what);
  std::string Str(const char* what);
  /// Reads a vector that must have `expected` entries (-1: any).
  Eigen::VectorXf Floats(const char* what, Eigen::Index expected);
  Eigen::MatrixXf FloatsM(const char* what, Eigen::Index rows, Eigen::Index cols);
  Eigen::VectorXd Doubles(const char* what, Eigen::Index expected);
  Eigen::MatrixXd DoublesM(const char* what, Eigen::Index rows, Eigen::Index cols);
  void ExpectEnd();
  /// Bytes not read yet (before the checksum).
  size_t remaining() const { return end_ - pos_; }
  [[noreturn]] void Fail(const std::string& what) const;
  const std::string& file() const { return file_; }

 private:
  void Raw(void* p, size_t n, const char* what);
  template <class Vec>
  Vec ReadVector(const char* what, Eigen::Index expected);
  template <class Mat>
  Mat ReadMatrix(const char* what, Eigen::Index rows, Eigen::Index cols);
  std::string file_, data_;
  size_t pos_ = 0, end_ = 0;
};

std::uint64_t Fnv1a(const char* data, size_t n);

class Optimizer;
class Normalizer;
/// The learners' shared parts, in the same layout in every checkpoint: an optimiser's moments and step
/// count, a normaliser's mean, m2 and count. `what` names the field in a reader's error.
void WriteOptimizer(ByteWriter& w, const Optimizer& o);
void ReadOptimizer(ByteReader& r, const char* what, Optimizer* o);
void WriteNormalizer(ByteWriter& w, const Normalizer& n);
void ReadNormalizer(ByteReader& r, Eigen::Index dim, Normalizer* n);

/// Parses a network architecture read from `r` ("17-64-64-1 relu,relu,tanh") into hidden widths and the
/// hidden activation, refusing (naming the file) one whose weights, with `inputs` and `outputs`, could
/// not fit in the bytes left, so a corrupt size never turns into a huge allocation.
void ReadArchitectureThatFits(ByteReader& r, const std::string& text, int inputs, int outputs,
                              std::vector<int>* hidden, std::string* activation);

}  // namespace ft
