#include "petrel/cortex/analysis/transient.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "ctmc_kernels.h"
#include "ctmc_solvers.h"

namespace petrel::cortex {

PoissonWeights ComputePoissonWeights(double lambda, double epsilon) {
  if (!(lambda >= 0.0) || !std::isfinite(lambda)) {
    throw std::invalid_argument("Poisson rate " + std::to_string(lambda) + " is not >= 0");
  }
  if (!(epsilon > 0.0 && epsilon < 1.0)) {
    throw std::invalid_argument("truncation error bound must be in (0, 1)");
  }
  PoissonWeights out;
  if (lambda == 0.0) {
    out.weights = {1.0};
    return out;
  }
  // Unnormalized weights w_k = Poisson(k) * c around the mode, where w_mode = 1;
  // they never underflow before the tails are below epsilon.
  const auto mode = static_cast<long long>(std::floor(lambda));
  if (mode > 1'000'000'000LL) {
    throw std::invalid_argument(
        "uniformization needs more than 10^9 terms (rate * time = " + std::to_string(lambda) + ")");
  }
  std::vector<double> right{1.0};  // w_mode, w_mode+1, ...
  std::vector<double> left;        // w_mode-1, w_mode-2, ...
  double total = 1.0;
  const double budget = epsilon / 4.0;  // per side, relative to the kept mass
  // Right tail: for k > lambda the ratio w_{k+1}/w_k = lambda/(k+1) < 1
  // decreases, so sum_{k>R} w_k <= w_{R+1} / (1 - lambda/(R+2)).
  double right_bound = 0.0;
  for (long long k = mode;; ++k) {
    const double next = right.back() * lambda / static_cast<double>(k + 1);
    const double ratio = lambda / static_cast<double>(k + 2);
    if (ratio < 1.0) {
      right_bound = next / (1.0 - ratio);
      if (right_bound <= budget * total) break;
    }
    right.push_back(next);
    total += next;
  }
  // Left tail: for k < lambda the ratio w_{k-1}/w_k = k/lambda < 1 decreases
  // going left, so sum_{k<L} w_k <= w_{L-1} / (1 - (L-1)/lambda).
  double left_bound = 0.0;
  for (long long k = mode; k > 0;) {
    const double next = (left.empty() ? 1.0 : left.back()) * static_cast<double>(k) / lambda;
    const double ratio = static_cast<double>(k - 1) / lambda;
    left_bound = next / (1.0 - ratio);
    if (left_bound <= budget * total) break;
    left.push_back(next);
    total += next;
    --k;
    if (k == 0) left_bound = 0.0;
  }
  out.left = static_cast<int>(mode - static_cast<long long>(left.size()));
  out.right = static_cast<int>(mode + static_cast<long long>(right.size()) - 1);
  out.weights.reserve(left.size() + right.size());
  for (auto it = left.rbegin(); it != left.rend(); ++it) out.weights.push_back(*it / total);
  for (double w : right) out.weights.push_back(w / total);
  out.tail_bound = (left_bound + right_bound) / total;
  return out;
}

TransientResult SolveTransient(const Ctmc& ctmc, const std::vector<double>& times,
                               const std::vector<std::vector<double>>& rewards,
                               const TransientOptions& options) {
  const int n = ctmc.num_states();
  for (double t : times) {
    if (!(t >= 0.0) || !std::isfinite(t)) {
      throw std::invalid_argument("transient time " + std::to_string(t) + " is not >= 0");
    }
  }
  gspn_internal::CheckShape(ctmc);
  for (const std::vector<double>& r : rewards) {
    if (r.size() != static_cast<std::size_t>(n)) {
      throw std::invalid_argument("a reward vector of " + std::to_string(r.size()) +
                                  " entries for a chain of " + std::to_string(n) + " states");
    }
  }
  TransientResult out;
  const double q = n > 0 ? *std::max_element(ctmc.exit_rates.begin(), ctmc.exit_rates.end()) : 0.0;
  out.uniformization_rate = q;
  std::vector<PoissonWeights> poisson;
  int last = 0;
  for (double t : times) {
    poisson.push_back(ComputePoissonWeights(q * t, options.epsilon));
    last = std::max(last, poisson.back().right);
  }
  // Distributions are summed only when asked for; the reward values always.
  std::vector<Eigen::VectorXd> acc(options.keep_distributions ? times.size() : 0,
                                   Eigen::VectorXd::Zero(n));
  std::vector<std::vector<double>> values_at(times.size(),
                                             std::vector<double>(rewards.size(), 0.0));
  std::vector<double> dots(rewards.size());
  const gspn_internal::RateCodes codes(ctmc);
  Eigen::VectorXd stay(n);
  for (int j = 0; j < n; ++j) {
    stay[j] = q > 0.0 ? 1.0 - ctmc.exit_rates[static_cast<std::size_t>(j)] / q : 1.0;
  }
  const double scale = q > 0.0 ? 1.0 / q : 0.0;
  Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(ctmc.initial.data(), n);
  Eigen::VectorXd y(n);
  const auto start = std::chrono::steady_clock::now();
  auto last_report = start;
  for (int k = 0;; ++k) {
    bool dotted = false;
    for (std::size_t i = 0; i < times.size(); ++i) {
      const PoissonWeights& w = poisson[i];
      if (k < w.left || k > w.right) continue;
      const double weight = w.weights[static_cast<std::size_t>(k - w.left)];
      if (!dotted) {
        for (std::size_t r = 0; r < rewards.size(); ++r) {
          dots[r] = x.dot(Eigen::Map<const Eigen::VectorXd>(rewards[r].data(), n));
        }
        dotted = true;
      }
      for (std::size_t r = 0; r < rewards.size(); ++r) values_at[i][r] += weight * dots[r];
      if (options.keep_distributions) acc[i] += weight * x;
    }
    if (k == last) break;
    // y = x P with P = I + Q / q.
    const double* xs = x.data();
    double* ys = y.data();
    codes.Columns(ctmc, xs, [&](int j, double flow) { ys[j] = stay[j] * xs[j] + scale * flow; });
    x.swap(y);
    ++out.iterations;
    if (options.progress) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_report >= std::chrono::milliseconds(options.progress_period_ms)) {
        last_report = now;
        SolverProgress p;
        p.phase = "transient";
        p.iteration = k + 1;
        p.iterations = last;
        p.seconds = std::chrono::duration<double>(now - start).count();
        options.progress(p);
      }
    }
  }
  for (std::size_t i = 0; i < times.size(); ++i) {
    TransientPoint point;
    point.time = times[i];
    point.left = poisson[i].left;
    point.right = poisson[i].right;
    // Normalizing by the kept mass moves each kept term by at most the tail
    // mass, and the dropped terms are the tail mass again.
    point.error_bound = 2.0 * poisson[i].tail_bound;
    point.values = std::move(values_at[i]);
    if (options.keep_distributions) point.distribution.assign(acc[i].data(), acc[i].data() + n);
    out.points.push_back(std::move(point));
  }
  return out;
}

}  // namespace petrel::cortex
