#pragma once
// A multilayer perceptron over whole batches (columns are samples), with backward passes for learning.
// All parameters live in one contiguous vector (weights then bias, layer by layer), so optimisers,
// soft updates and checkpoints work on flat vectors. Scratch matrices are kept between calls: a
// forward/backward pair on the same batch size allocates nothing.
//
// Float in training (twice the SIMD width of double, and the nets' precision needs are modest); the
// template also builds in double, which the gradient tests use against central differences.

#include <Eigen/Core>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace ft {

enum class Activation { kLinear, kRelu, kTanh };
Activation ParseActivation(const std::string& name);  ///< "linear", "relu", "tanh"; @throws InputError
const char* ActivationName(Activation a);

/// The hidden widths and hidden activation of an architecture written by Mlp::Describe()
/// ("17-64-64-1 relu,relu,tanh" -> {64, 64}, "relu"). @throws InputError when it is not one.
void ParseArchitecture(const std::string& text, std::vector<int>* hidden, std::string* activation);

template <class Scalar>
class Mlp {
 public:
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using MatMap = Eigen::Map<Matrix>;
  using VecMap = Eigen::Map<Vector>;

  Mlp() = default;
  /// sizes = {in, h1, ..., out}; activations has sizes.size() - 1 entries (one per layer).
  Mlp(std::vector<int> sizes, std::vector<Activation> activations);
  Mlp(const Mlp& other);
  Mlp& operator=(const Mlp& other);

  /// Uniform(-1/sqrt(fan_in), 1/sqrt(fan_in)) weights and biases (the DDPG paper's init); the last layer
  /// uniform(-last_scale, last_scale), so initial outputs are near zero.
  void Init(std::mt19937_64& rng, Scalar last_scale = Scalar(3e-3));

  /// Y = f(X), X is in x batch. Keeps what Backward needs.
  const Matrix& Forward(const Matrix& X);
  /// From dL/dY of the last Forward: accumulates dL/dparams into `grad` (same layout as params) when
  /// grad != nullptr, and returns dL/dX.
  const Matrix& Backward(const Matrix& dY, Vector* grad);

  Vector& params() { return params_; }
  const Vector& params() const { return params_; }
  int in() const { return sizes_.front(); }
  int out() const { return sizes_.back(); }
  const std::vector<int>& sizes() const { return sizes_; }
  const std::vector<Activation>& activations() const { return activations_; }
  /// "8-64-64-2 relu,relu,tanh"
  std::string Describe() const;

 private:
  void Bind();
  MatMap W(size_t l) { return MatMap(params_.data() + w_off_[l], sizes_[l + 1], sizes_[l]); }
  VecMap b(size_t l) { return VecMap(params_.data() + b_off_[l], sizes_[l + 1]); }

  std::vector<int> sizes_;
  std::vector<Activation> activations_;
  std::vector<Eigen::Index> w_off_, b_off_;
  Vector params_;
  std::vector<Matrix> a_;   // a_[0] = input, a_[l + 1] = output of layer l
  std::vector<Matrix> d_;   // scratch for backward
  Matrix dx_;
};

extern template class Mlp<float>;
extern template class Mlp<double>;

}  // namespace ft
