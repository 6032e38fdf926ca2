#include "policy/learning/mlp.h"

#include <cmath>
#include <sstream>

#include "common/errors.h"

namespace ft {

Activation ParseActivation(const std::string& name) {
  if (name == "linear") return Activation::kLinear;
  if (name == "relu") return Activation::kRelu;
  if (name == "tanh") return Activation::kTanh;
  throw InputError("activation: expected linear, relu or tanh, got '" + name + "'");
}

const char* ActivationName(Activation a) {
  switch (a) {
    case Activation::kLinear: return "linear";
    case Activation::kRelu: return "relu";
    case Activation::kTanh: return "tanh";
  }
  return "?";
}

void ParseArchitecture(const std::string& text, std::vector<int>* hidden, std::string* activation) {
  const auto space = text.find(' ');
  std::vector<int> sizes;
  std::stringstream ss(text.substr(0, space));
  std::string cell;
  try {
    while (std::getline(ss, cell, '-')) sizes.push_back(std::stoi(cell));
  } catch (const std::exception&) {
    sizes.clear();
  }
  if (space == std::string::npos || sizes.size() < 3) throw InputError("network architecture '" + text + "' is malformed");
  hidden->assign(sizes.begin() + 1, sizes.end() - 1);
  const std::string acts = text.substr(space + 1);
  *activation = acts.substr(0, acts.find(','));
  ParseActivation(*activation);
}

template <class Scalar>
Mlp<Scalar>::Mlp(std::vector<int> sizes, std::vector<Activation> activations)
    : sizes_(std::move(sizes)), activations_(std::move(activations)) {
  if (sizes_.size() < 2 || activations_.size() != sizes_.size() - 1) {
    throw InputError("network: expected at least an input and an output size and one activation per layer");
  }
  Eigen::Index n = 0;
  for (size_t l = 0; l + 1 < sizes_.size(); ++l) {
    if (sizes_[l] <= 0 || sizes_[l + 1] <= 0) throw InputError("network: layer sizes must be positive");
    w_off_.push_back(n);
    n += static_cast<Eigen::Index>(sizes_[l]) * sizes_[l + 1];
    b_off_.push_back(n);
    n += sizes_[l + 1];
  }
  params_ = Vector::Zero(n);
  Bind();
}

template <class Scalar>
Mlp<Scalar>::Mlp(const Mlp& o) : sizes_(o.sizes_), activations_(o.activations_), w_off_(o.w_off_), b_off_(o.b_off_),
                                 params_(o.params_) {
  Bind();
}

template <class Scalar>
Mlp<Scalar>& Mlp<Scalar>::operator=(const Mlp& o) {
  sizes_ = o.sizes_;
  activations_ = o.activations_;
  w_off_ = o.w_off_;
  b_off_ = o.b_off_;
  params_ = o.params_;
  Bind();
  return *this;
}

template <class Scalar>
void Mlp<Scalar>::Bind() {
  a_.assign(sizes_.size(), Matrix());
  d_.assign(sizes_.size(), Matrix());
}

template <class Scalar>
void Mlp<Scalar>::Init(std::mt19937_64& rng, Scalar last_scale) {
  // Our own uniform from raw 64-bit draws: identical on every compiler (std distributions are not).
  const auto uniform = [&](Scalar lim) {
    const double u = static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
    return static_cast<Scalar>((2.0 * u - 1.0) * lim);
  };
  for (size_t l = 0; l + 1 < sizes_.size(); ++l) {
    const bool last = l + 2 == sizes_.size();
    const Scalar lim = last ? last_scale : Scalar(1.0 / std::sqrt(static_cast<double>(sizes_[l])));
    auto w = W(l);
    for (Eigen::Index j = 0; j < w.cols(); ++j) {
      for (Eigen::Index i = 0; i < w.rows(); ++i) w(i, j) = uniform(lim);
    }
    auto bias = b(l);
    for (Eigen::Index i = 0; i < bias.size(); ++i) bias(i) = uniform(lim);
  }
}

template <class Scalar>
const typename Mlp<Scalar>::Matrix& Mlp<Scalar>::Forward(const Matrix& X) {
  a_[0] = X;
  for (size_t l = 0; l + 1 < sizes_.size(); ++l) {
    Matrix& y = a_[l + 1];
    y.resize(sizes_[l + 1], X.cols());
    y.noalias() = W(l) * a_[l];
    y.colwise() += b(l);
    switch (activations_[l]) {
      case Activation::kLinear: break;
      case Activation::kRelu: y = y.cwiseMax(Scalar(0)); break;
      case Activation::kTanh: y = y.array().tanh().matrix(); break;
    }
  }
  return a_.back();
}

template <class Scalar>
const typename Mlp<Scalar>::Matrix& Mlp<Scalar>::Backward(const Matrix& dY, Vector* grad) {
  const size_t L = sizes_.size() - 1;
  Matrix* delta = &d_[L];
  *delta = dY;
  for (size_t l = L; l-- > 0;) {
    // Through the activation: y = f(z); the derivative from the output a_[l + 1].
    Matrix& dz = *delta;
    const Matrix& y = a_[l + 1];
    switch (activations_[l]) {
      case Activation::kLinear: break;
      case Activation::kRelu: dz = (y.array() > Scalar(0)).select(dz, Scalar(0)); break;
      case Activation::kTanh: dz.array() *= Scalar(1) - y.array().square(); break;
    }
    if (grad != nullptr) {
      MatMap gw(grad->data() + w_off_[l], sizes_[l + 1], sizes_[l]);
      VecMap gb(grad->data() + b_off_[l], sizes_[l + 1]);
      gw.noalias() += dz * a_[l].transpose();
      gb.noalias() += dz.rowwise().sum();
    }
    Matrix& next = l == 0 ? dx_ : d_[l];
    next.resize(sizes_[l], dz.cols());
    next.noalias() = W(l).transpose() * dz;
    delta = &next;
  }
  return dx_;
}

template <class Scalar>
std::string Mlp<Scalar>::Describe() const {
  std::ostringstream out;
  for (size_t i = 0; i < sizes_.size(); ++i) out << (i ? "-" : "") << sizes_[i];
  out << " ";
  for (size_t i = 0; i < activations_.size(); ++i) out << (i ? "," : "") << ActivationName(activations_[i]);
  return out.str();
}

template class Mlp<float>;
template class Mlp<double>;

}  // namespace ft
