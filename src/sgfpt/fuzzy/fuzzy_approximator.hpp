// Zero-order Takagi–Sugeno approximator of a scalar function (SPEC 5.1): rules
// "if x is M_i then y = y_i" on uniform nodes c_i, weighted-average defuzzification.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "sgfpt/config.hpp"

namespace sgfpt {

class FuzzyApproximator {
 public:
  // Consequents y_i = f(c_i) of the approximated function f at the nodes.
  template <class Function>
  FuzzyApproximator(const FuzzyPartition& p, Function&& f)
      : membership_(p.membership), lo_(p.range[0]), hi_(p.range[1]),
        h_((p.range[1] - p.range[0]) / (p.rules - 1)),
        sigma_(p.sigma > 0.0 ? p.sigma : h_ / 2.0) {  // default: half the node spacing
    nodes_.resize(static_cast<size_t>(p.rules));
    y_.resize(nodes_.size());
    for (size_t i = 0; i < nodes_.size(); ++i) {
      nodes_[i] = lo_ + h_ * static_cast<double>(i);
      y_[i] = f(nodes_[i]);
    }
    nodes_.back() = hi_;
    y_.back() = f(hi_);
    two_sigma2_ = 2.0 * sigma_ * sigma_;
  }

  double operator()(double x) const {
    x = std::clamp(x, lo_, hi_);  // inputs outside the range are clamped to it
    return membership_ == Membership::triangle ? triangle(x) : gaussian(x);
  }

  const std::vector<double>& nodes() const { return nodes_; }
  const std::vector<double>& consequents() const { return y_; }
  double membership(size_t i, double x) const;

 private:
  // Triangles forming a partition of unity: only the two rules around x fire, with degrees
  // 1 − w and w, so the weighted average is the linear interpolation of the consequents.
  double triangle(double x) const {
    const size_t last = nodes_.size() - 2;
    size_t i = static_cast<size_t>(std::floor((x - lo_) / h_));
    if (i > last) i = last;
    const double w = (x - nodes_[i]) / h_;
    return (1.0 - w) * y_[i] + w * y_[i + 1];
  }

  double gaussian(double x) const {
    double num = 0.0, den = 0.0;
    for (size_t i = 0; i < nodes_.size(); ++i) {
      const double d = x - nodes_[i];
      const double mu = std::exp(-(d * d) / two_sigma2_);
      num += mu * y_[i];
      den += mu;
    }
    return num / den;
  }

  Membership membership_;
  double lo_, hi_, h_, sigma_, two_sigma2_ = 0.0;
  std::vector<double> nodes_, y_;
};

inline double FuzzyApproximator::membership(size_t i, double x) const {
  x = std::clamp(x, lo_, hi_);
  if (membership_ == Membership::gaussian) {
    const double d = x - nodes_[i];
    return std::exp(-(d * d) / two_sigma2_);
  }
  return std::max(0.0, 1.0 - std::fabs(x - nodes_[i]) / h_);
}

}  // namespace sgfpt
