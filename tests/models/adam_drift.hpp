#pragma once
// How far Adam can carry a parameter away from PyTorch's when each gradient is known only to
// a tolerance: the bound the twin tests add to a parameter's own tolerance after Adam steps.
//
// Adam divides by sqrt(v), so a gradient that is small (relative to its tolerance) and computed
// with one build's rounding can move its parameter by up to a whole step more or less than the
// twin's: a fixed tolerance after the steps then holds at one set of compiler flags only. The
// bound follows the first-order error of each step, with the gradient error
// dg = rel |g| + abs (the tolerance the tests accept for a gradient):
//   dm = b1 dm + (1 - b1) dg,   dv = b2 dv + (1 - b2) (2 |g| dg + dg^2)
//   s = sqrt(v) / c2,           ds = min(sqrt(dv), dv / (2 sqrt(v))) / c2
//   step error = (lr / c1) (dm + |m| ds / (s + eps)) / (s + eps)
// capped at twice the largest step Adam takes (a sign flip): lr max(1, (1 - b1) / sqrt(1 - b2)).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace wavedir::test {

class AdamDriftBound {
 public:
  AdamDriftBound(std::size_t n, double lr, double beta1, double beta2, double eps, double grad_rel, double grad_abs)
      : lr_(lr), b1_(beta1), b2_(beta2), eps_(eps), rel_(grad_rel), abs_(grad_abs),
        m_(n), v_(n), dm_(n), dv_(n), drift_(n) {}

  // One step with the gradients the model computed (the step itself is the caller's).
  template <typename T>
  void step(const T* grads) {
    ++t_;
    const double c1 = 1 - std::pow(b1_, t_), c2 = std::sqrt(1 - std::pow(b2_, t_));
    const double cap = 2 * lr_ * std::max(1.0, (1 - b1_) / std::sqrt(1 - b2_));
    for (std::size_t i = 0; i < drift_.size(); ++i) {
      const double g = double(grads[i]), dg = rel_ * std::abs(g) + abs_;
      m_[i] = b1_ * m_[i] + (1 - b1_) * g;
      v_[i] = b2_ * v_[i] + (1 - b2_) * g * g;
      dm_[i] = b1_ * dm_[i] + (1 - b1_) * dg;
      dv_[i] = b2_ * dv_[i] + (1 - b2_) * (2 * std::abs(g) * dg + dg * dg);
      const double s = std::sqrt(v_[i]) / c2;
      const double ds = (v_[i] > 0 ? std::min(std::sqrt(dv_[i]), dv_[i] / (2 * std::sqrt(v_[i]))) : std::sqrt(dv_[i])) / c2;
      const double error = (lr_ / c1) * (dm_[i] + std::abs(m_[i]) * ds / (s + eps_)) / (s + eps_);
      drift_[i] += std::min(error, cap);
    }
  }

  // The bound on parameter i's distance from the twin's after the steps so far.
  double operator[](std::size_t i) const { return drift_[i]; }

 private:
  double lr_, b1_, b2_, eps_, rel_, abs_;
  int t_ = 0;
  std::vector<double> m_, v_, dm_, dv_, drift_;
};

}  // namespace wavedir::test
