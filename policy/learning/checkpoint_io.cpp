#include "policy/learning/checkpoint_io.h"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "common/atomic_file.h"
#include "common/errors.h"
#include "policy/learning/components.h"
#include "policy/learning/mlp.h"
#include "policy/learning/optim.h"

namespace ft {
namespace {
constexpr char kMagic[8] = {'F', 'T', 'C', 'K', 'P', 'T', '\n', '\0'};
}

std::uint64_t Fnv1a(const char* data, size_t n) {
  std::uint64_t h = 1469598103934665603ULL;
  for (size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ULL;
  }
  return h;
}

void ByteWriter::U64(std::uint64_t v) { Raw(&v, sizeof v); }
void ByteWriter::F64(double v) { Raw(&v, sizeof v); }
void ByteWriter::Str(const std::string& s) {
  U64(s.size());
  Raw(s.data(), s.size());
}
void ByteWriter::Floats(const Eigen::VectorXf& v) {
  U64(static_cast<std::uint64_t>(v.size()));
  Raw(v.data(), sizeof(float) * static_cast<size_t>(v.size()));
}
void ByteWriter::FloatsM(const Eigen::MatrixXf& m) {
  U64(static_cast<std::uint64_t>(m.rows()));
  U64(static_cast<std::uint64_t>(m.cols()));
  Raw(m.data(), sizeof(float) * static_cast<size_t>(m.size()));
}
void ByteWriter::Doubles(const Eigen::VectorXd& v) {
  U64(static_cast<std::uint64_t>(v.size()));
  Raw(v.data(), sizeof(double) * static_cast<size_t>(v.size()));
}
void ByteWriter::DoublesM(const Eigen::MatrixXd& m) {
  U64(static_cast<std::uint64_t>(m.rows()));
  U64(static_cast<std::uint64_t>(m.cols()));
  Raw(m.data(), sizeof(double) * static_cast<size_t>(m.size()));
}

ByteWriter::ByteWriter(size_t reserve) {
  data_.reserve(reserve + sizeof kMagic + sizeof(std::uint32_t) + sizeof(std::uint64_t));
  data_.append(kMagic, sizeof kMagic);
  const std::uint32_t version = kCheckpointVersion;
  Raw(&version, sizeof version);
}

void ByteWriter::Save(const std::filesystem::path& path) {
  const std::uint64_t sum = Fnv1a(data_.data(), data_.size());
  Raw(&sum, sizeof sum);
  try {
    WriteFileAtomic(path, data_);
  } catch (...) {
    data_.resize(data_.size() - sizeof sum);
    throw;
  }
  data_.resize(data_.size() - sizeof sum);
}

ByteReader::ByteReader(const std::filesystem::path& path) : file_(path.string()) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(file_ + ": checkpoint not found or unreadable");
  std::ostringstream ss;
  ss << in.rdbuf();
  data_ = ss.str();
  const size_t header = sizeof kMagic + sizeof(std::uint32_t);
  if (data_.size() < header + sizeof(std::uint64_t) || std::memcmp(data_.data(), kMagic, sizeof kMagic) != 0) {
    throw InputError(file_ + ": not a FrenetTrack checkpoint (bad magic or too short: " +
                     std::to_string(data_.size()) + " bytes)");
  }
  std::uint32_t version = 0;
  std::memcpy(&version, data_.data() + sizeof kMagic, sizeof version);
  if (version != kCheckpointVersion) {
    throw InputError(file_ + ": checkpoint format version " + std::to_string(version) + ", this build reads version " +
                     std::to_string(kCheckpointVersion));
  }
  end_ = data_.size() - sizeof(std::uint64_t);
  std::uint64_t stored = 0;
  std::memcpy(&stored, data_.data() + end_, sizeof stored);
  if (Fnv1a(data_.data(), end_) != stored) {
    throw InputError(file_ + ": checkpoint checksum mismatch (truncated or corrupted file)");
  }
  pos_ = header;
}

void ByteReader::Fail(const std::string& what) const { throw InputError(file_ + ": checkpoint: " + what); }

void ByteReader::Raw(void* p, size_t n, const char* what) {
  if (n > end_ - pos_) Fail(std::string(what) + ": truncated at byte " + std::to_string(pos_));
  std::memcpy(p, data_.data() + pos_, n);
  pos_ += n;
}

std::uint64_t ByteReader::U64(const char* what) {
  std::uint64_t v = 0;
  Raw(&v, sizeof v, what);
  return v;
}
double ByteReader::F64(const char* what) {
  double v = 0;
  Raw(&v, sizeof v, what);
  return v;
}
std::string ByteReader::Str(const char* what) {
  const std::uint64_t n = U64(what);
  if (n > end_ - pos_) Fail(std::string(what) + ": length " + std::to_string(n) + " beyond the file");
  std::string s(data_.data() + pos_, n);
  pos_ += n;
  return s;
}
template <class Vec>
Vec ByteReader::ReadVector(const char* what, Eigen::Index expected) {
  using Scalar = typename Vec::Scalar;
  const std::uint64_t n = U64(what);
  if (expected >= 0 && n != static_cast<std::uint64_t>(expected)) {
    Fail(std::string(what) + ": " + std::to_string(n) + " values, expected " + std::to_string(expected));
  }
  if (n > (end_ - pos_) / sizeof(Scalar)) Fail(std::string(what) + ": truncated");
  Vec v(static_cast<Eigen::Index>(n));
  Raw(v.data(), sizeof(Scalar) * n, what);
  return v;
}

template <class Mat>
Mat ByteReader::ReadMatrix(const char* what, Eigen::Index rows, Eigen::Index cols) {
  const std::uint64_t r = U64(what), c = U64(what);
  if (r != static_cast<std::uint64_t>(rows) || c != static_cast<std::uint64_t>(cols)) {
    Fail(std::string(what) + ": " + std::to_string(r) + "x" + std::to_string(c) + ", expected " +
         std::to_string(rows) + "x" + std::to_string(cols));
  }
  Mat m(rows, cols);
  Raw(m.data(), sizeof(typename Mat::Scalar) * static_cast<size_t>(m.size()), what);
  return m;
}

Eigen::VectorXf ByteReader::Floats(const char* what, Eigen::Index expected) {
  return ReadVector<Eigen::VectorXf>(what, expected);
}
Eigen::MatrixXf ByteReader::FloatsM(const char* what, Eigen::Index rows, Eigen::Index cols) {
  return ReadMatrix<Eigen::MatrixXf>(what, rows, cols);
}
Eigen::VectorXd ByteReader::Doubles(const char* what, Eigen::Index expected) {
  return ReadVector<Eigen::VectorXd>(what, expected);
}
Eigen::MatrixXd ByteReader::DoublesM(const char* what, Eigen::Index rows, Eigen::Index cols) {
  return ReadMatrix<Eigen::MatrixXd>(what, rows, cols);
}
void ByteReader::ExpectEnd() {
  if (pos_ != end_) Fail(std::to_string(end_ - pos_) + " unexpected bytes at the end");
}

void ReadArchitectureThatFits(ByteReader& r, const std::string& text, int inputs, int outputs,
                              std::vector<int>* hidden, std::string* activation) {
  std::vector<int> inner;
  try {
    ParseArchitecture(text, &inner, activation);
  } catch (const InputError& e) {
    r.Fail(e.what());
  }
  // The weights of the network the agent will build: these inputs and outputs, the file's hidden widths.
  double weights = 0.0, width = inputs;
  inner.push_back(outputs);
  for (const int next : inner) {
    if (next <= 0) r.Fail("network architecture '" + text + "': layer sizes must be positive");
    weights += width * next + next;
    width = next;
  }
  inner.pop_back();
  if (weights * sizeof(float) > static_cast<double>(r.remaining())) {
    // Most often a policy for another observation (one trained before the observation grew): say so.
    const int file_inputs = std::atoi(text.c_str());
    if (file_inputs != inputs) {
      r.Fail("network architecture '" + text + "': a policy for " + std::to_string(file_inputs) +
             " observation values, expected " + std::to_string(inputs) + " (trained for another observation: retrain it)");
    }
    r.Fail("network architecture '" + text + "' needs more weights than the file holds");
  }
  *hidden = inner;
}

void WriteOptimizer(ByteWriter& w, const Optimizer& o) {
  w.Floats(o.m());
  w.Floats(o.v());
  w.U64(static_cast<std::uint64_t>(o.t()));
}

void ReadOptimizer(ByteReader& r, const char* what, Optimizer* o) {
  o->m() = r.Floats(what, o->m().size());
  o->v() = r.Floats(what, o->v().size());
  o->t() = static_cast<long long>(r.U64(what));
}

void WriteNormalizer(ByteWriter& w, const Normalizer& n) {
  w.Doubles(n.mean());
  w.Doubles(n.m2());
  w.U64(static_cast<std::uint64_t>(n.count()));
}

void ReadNormalizer(ByteReader& r, Eigen::Index dim, Normalizer* n) {
  n->mean() = r.Doubles("normaliser mean", dim);
  n->m2() = r.Doubles("normaliser variance", dim);
  n->count() = static_cast<long long>(r.U64("normaliser count"));
}

}  // namespace ft
