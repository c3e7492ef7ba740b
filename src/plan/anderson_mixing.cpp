// SPDX-License-Identifier: Apache-2.0
#include "plan/anderson_mixing.hpp"

#include <cmath>

namespace ghpf::detail {

namespace {

// Solves the small symmetric system M gamma = r by Cholesky; a Tikhonov shift of 1e-12 of the
// trace keeps nearly dependent history columns from blowing gamma up. False if not positive.
bool solve_normal_equations(std::vector<double> m, std::vector<double>& r, std::size_t k) {
  double trace = 0.0;
  for (std::size_t i = 0; i < k; ++i) trace += m[i * k + i];
  if (!(trace > 0.0)) return false;
  for (std::size_t i = 0; i < k; ++i) m[i * k + i] += 1e-12 * trace;
  for (std::size_t j = 0; j < k; ++j) {
    double d = m[j * k + j];
    for (std::size_t p = 0; p < j; ++p) d -= m[j * k + p] * m[j * k + p];
    if (!(d > 0.0)) return false;
    d = std::sqrt(d);
    m[j * k + j] = d;
    for (std::size_t i = j + 1; i < k; ++i) {
      double s = m[i * k + j];
      for (std::size_t p = 0; p < j; ++p) s -= m[i * k + p] * m[j * k + p];
      m[i * k + j] = s / d;
    }
  }
  for (std::size_t i = 0; i < k; ++i) {  // L y = r
    double s = r[i];
    for (std::size_t p = 0; p < i; ++p) s -= m[i * k + p] * r[p];
    r[i] = s / m[i * k + i];
  }
  for (std::size_t i = k; i-- > 0;) {  // L^T gamma = y
    double s = r[i];
    for (std::size_t p = i + 1; p < k; ++p) s -= m[p * k + i] * r[p];
    r[i] = s / m[i * k + i];
  }
  return true;
}

}  // namespace

AndersonMixing::AndersonMixing(std::size_t depth, std::span<const std::uint8_t> mask)
    : depth_(depth), mask_(mask) {}

void AndersonMixing::reset() {
  has_last_ = false;
  d_x_.clear();
  d_f_.clear();
}

void AndersonMixing::step(std::span<double> x, std::span<const double> g, double beta) {
  const std::size_t n = x.size();
  std::vector<double> f(n, 0.0);
  for (std::size_t c = 0; c < n; ++c) {
    if (mask_[c]) f[c] = g[c] - x[c];
  }
  if (has_last_ && depth_ > 0) {
    std::vector<double> dx(n), df(n);
    for (std::size_t c = 0; c < n; ++c) {
      dx[c] = x[c] - last_x_[c];
      df[c] = f[c] - last_f_[c];
    }
    d_x_.push_back(std::move(dx));
    d_f_.push_back(std::move(df));
    if (d_f_.size() > depth_) {
      d_x_.pop_front();
      d_f_.pop_front();
    }
  }
  last_x_.assign(x.begin(), x.end());
  last_f_ = f;
  has_last_ = true;

  const std::size_t k = d_f_.size();
  std::vector<double> gamma(k, 0.0);
  if (k > 0) {
    std::vector<double> m(k * k, 0.0);
    for (std::size_t i = 0; i < k; ++i) {
      for (std::size_t j = 0; j <= i; ++j) {
        double s = 0.0;
        for (std::size_t c = 0; c < n; ++c) s += d_f_[i][c] * d_f_[j][c];
        m[i * k + j] = m[j * k + i] = s;
      }
      double s = 0.0;
      for (std::size_t c = 0; c < n; ++c) s += d_f_[i][c] * f[c];
      gamma[i] = s;
    }
    if (!solve_normal_equations(m, gamma, k)) {
      reset();
      gamma.assign(0, 0.0);
    }
  }
  for (std::size_t c = 0; c < n; ++c) {
    if (!mask_[c]) continue;
    double next = x[c] + beta * f[c];
    for (std::size_t i = 0; i < gamma.size(); ++i) {
      next -= (d_x_[i][c] + beta * d_f_[i][c]) * gamma[i];
    }
    x[c] = next;
  }
}

}  // namespace ghpf::detail
