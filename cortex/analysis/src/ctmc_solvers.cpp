#include "ctmc_solvers.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/SparseLU>

#include "ctmc_kernels.h"

namespace petrel::cortex::gspn_internal {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kAutoOmega = 1.2;

class ProgressTimer {
 public:
  explicit ProgressTimer(const SteadyStateOptions& options) : options_(options) {}
  void Tick(const char* phase, long long iteration, double change) {
    if (!options_.progress) return;
    const auto now = Clock::now();
    if (now - last_ < std::chrono::milliseconds(options_.progress_period_ms)) return;
    last_ = now;
    SolverProgress p;
    p.phase = phase;
    p.iteration = iteration;
    p.change = change;
    p.seconds = std::chrono::duration<double>(now - start_).count();
    options_.progress(p);
  }

 private:
  const SteadyStateOptions& options_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_ = start_;
};

std::string SorName(double omega) {
  if (omega == 1.0) return "gauss-seidel";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "sor(%g)", omega);
  return buffer;
}

StationaryResult SolveDirect(const Ctmc& ctmc) {
  // Q^T pi = 0 with the last equation replaced by sum(pi) = 1.
  const int n = ctmc.num_states();
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(ctmc.num_edges() + 2 * n));
  const int* outer = ctmc.rates.col_starts.data();
  const int* inner = ctmc.rates.row_index.data();
  const double* values = ctmc.rates.value.data();
  for (int j = 0; j < n - 1; ++j) {
    t.emplace_back(j, j, -ctmc.exit_rates[static_cast<std::size_t>(j)]);
    for (int k = outer[j]; k < outer[j + 1]; ++k) t.emplace_back(j, inner[k], values[k]);
  }
  for (int i = 0; i < n; ++i) t.emplace_back(n - 1, i, 1.0);
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(a);
  if (lu.info() != Eigen::Success) {
    throw std::runtime_error("sparse LU of the steady-state equations failed: " +
                             lu.lastErrorMessage());
  }
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
  b[n - 1] = 1.0;
  StationaryResult r;
  r.pi = lu.solve(b);
  for (int i = 0; i < n; ++i) r.pi[i] = std::max(0.0, r.pi[i]);
  r.pi /= r.pi.sum();
  r.method = "direct";
  return r;
}

// Gauss-Seidel (SOR with @p omega). With @p guarded, gives up (returns an
// empty pi) as soon as a sweep changes the solution ten times more than the
// best sweep so far did: over-relaxation that does not contract.
StationaryResult SolveGaussSeidel(const Ctmc& ctmc, const SteadyStateOptions& options, double omega,
                                  bool guarded) {
  const int n = ctmc.num_states();
  const double* exit = ctmc.exit_rates.data();
  const double max_exit = *std::max_element(ctmc.exit_rates.begin(), ctmc.exit_rates.end());
  const RateCodes codes(ctmc);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(n, 1.0 / n);
  double* xs = x.data();
  ProgressTimer timer(options);
  StationaryResult r;
  r.method = SorName(omega);
  double best = std::numeric_limits<double>::infinity();
  for (long long it = 1; it <= options.max_iterations; ++it) {
    double change = 0.0;
    double sum = 0.0;
    // Gauss-Seidel: column j reads the x[i] already updated in this sweep.
    codes.Columns(ctmc, xs, [&](int j, double flow) {
      double v = flow / exit[j];
      if (omega != 1.0) v = (1.0 - omega) * xs[j] + omega * v;
      // Relative to the new value; over-relaxation can make it negative for a
      // sweep, which must count as a change (not as none).
      if (v != 0.0) change = std::max(change, std::abs(v - xs[j]) / std::abs(v));
      xs[j] = v;
      sum += v;
    });
    x /= sum;
    timer.Tick("steady", it, change);
    if (guarded && it > 10 && !(change <= 10.0 * best)) return StationaryResult{};
    best = std::min(best, change);
    if (change <= options.tolerance) {
      r.residual = GeneratorResidual(ctmc, xs);
      if (r.residual <= options.tolerance * max_exit) {
        r.pi = std::move(x);
        r.iterations = it;
        return r;
      }
    }
  }
  throw std::runtime_error(r.method + " did not converge in " +
                           std::to_string(options.max_iterations) +
                           " sweeps (raise --max-iterations or try --omega)");
}

}  // namespace

Components FindComponents(const Ctmc& ctmc) {
  // Tarjan on the reversed graph (column j lists the predecessors of j): its
  // components are the same as the chain's.
  const int n = ctmc.num_states();
  const int* outer = ctmc.rates.col_starts.data();
  const int* inner = ctmc.rates.row_index.data();
  Components c;
  c.component.assign(static_cast<std::size_t>(n), -1);
  std::vector<int> order(static_cast<std::size_t>(n), -1);
  std::vector<int> low(static_cast<std::size_t>(n), 0);
  std::vector<int> stack;
  std::vector<std::pair<int, int>> frames;  // (state, next edge)
  int counter = 0;
  for (int root = 0; root < n; ++root) {
    if (order[static_cast<std::size_t>(root)] >= 0) continue;
    frames.emplace_back(root, outer[root]);
    order[static_cast<std::size_t>(root)] = low[static_cast<std::size_t>(root)] = counter++;
    stack.push_back(root);
    while (!frames.empty()) {
      auto& [v, e] = frames.back();
      if (e < outer[v + 1]) {
        const int w = inner[e++];
        if (order[static_cast<std::size_t>(w)] < 0) {
          order[static_cast<std::size_t>(w)] = low[static_cast<std::size_t>(w)] = counter++;
          stack.push_back(w);
          frames.emplace_back(w, outer[w]);
        } else if (c.component[static_cast<std::size_t>(w)] < 0) {
          low[static_cast<std::size_t>(v)] =
              std::min(low[static_cast<std::size_t>(v)], order[static_cast<std::size_t>(w)]);
        }
        continue;
      }
      const int done = v;
      frames.pop_back();
      if (!frames.empty()) {
        const int parent = frames.back().first;
        low[static_cast<std::size_t>(parent)] =
            std::min(low[static_cast<std::size_t>(parent)], low[static_cast<std::size_t>(done)]);
      }
      if (low[static_cast<std::size_t>(done)] == order[static_cast<std::size_t>(done)]) {
        int w;
        do {
          w = stack.back();
          stack.pop_back();
          c.component[static_cast<std::size_t>(w)] = c.count;
        } while (w != done);
        ++c.count;
      }
    }
  }
  c.bottom.assign(static_cast<std::size_t>(c.count), 1);
  for (int j = 0; j < n; ++j) {
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      const int i = inner[k];
      if (c.component[static_cast<std::size_t>(i)] != c.component[static_cast<std::size_t>(j)]) {
        c.bottom[static_cast<std::size_t>(c.component[static_cast<std::size_t>(i)])] = 0;
      }
    }
  }
  return c;
}

bool AllReach(const Ctmc& ctmc, int target) {
  const int n = ctmc.num_states();
  const int* outer = ctmc.rates.col_starts.data();
  const int* inner = ctmc.rates.row_index.data();
  std::vector<char> seen(static_cast<std::size_t>(n), 0);
  std::vector<int> queue{target};
  seen[static_cast<std::size_t>(target)] = 1;
  for (std::size_t h = 0; h < queue.size(); ++h) {
    const int j = queue[h];
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      if (!seen[static_cast<std::size_t>(inner[k])]) {
        seen[static_cast<std::size_t>(inner[k])] = 1;
        queue.push_back(inner[k]);
      }
    }
  }
  return static_cast<int>(queue.size()) == n;
}

StationaryResult SolveIrreducible(const Ctmc& ctmc, const SteadyStateOptions& options) {
  const int n = ctmc.num_states();
  if (n == 1) {
    StationaryResult r;
    r.pi = Eigen::VectorXd::Ones(1);
    r.method = "trivial";
    return r;
  }
  const bool direct = options.method == SteadyStateMethod::kDirect ||
                      (options.method == SteadyStateMethod::kAuto && n <= options.direct_limit);
  if (direct) {
    StationaryResult r = SolveDirect(ctmc);
    r.residual = GeneratorResidual(ctmc, r.pi.data());
    return r;
  }
  if (options.method == SteadyStateMethod::kAuto) {
    // SOR(1.2) halves the sweeps on Kanban; fall back to Gauss-Seidel when it
    // does not contract.
    StationaryResult r = SolveGaussSeidel(ctmc, options, kAutoOmega, true);
    if (r.pi.size() == n) return r;  // else it gave up
  }
  return SolveGaussSeidel(ctmc, options, options.omega, false);
}

std::vector<double> SolveSojourn(const Ctmc& ctmc, const std::vector<char>& in_set,
                                 const std::vector<double>& start,
                                 const SteadyStateOptions& options, long long* iterations) {
  const int n = ctmc.num_states();
  const int* outer = ctmc.rates.col_starts.data();
  const int* inner = ctmc.rates.row_index.data();
  const double* values = ctmc.rates.value.data();
  std::vector<int> local(static_cast<std::size_t>(n), -1);
  std::vector<int> members;
  for (int s = 0; s < n; ++s) {
    if (in_set[static_cast<std::size_t>(s)]) {
      local[static_cast<std::size_t>(s)] = static_cast<int>(members.size());
      members.push_back(s);
    }
  }
  std::vector<double> z(static_cast<std::size_t>(n), 0.0);
  const double* exit = ctmc.exit_rates.data();
  *iterations = 0;
  const int m = static_cast<int>(members.size());
  if (m == 0) return z;
  const bool direct = options.method == SteadyStateMethod::kDirect ||
                      (options.method == SteadyStateMethod::kAuto && m <= options.direct_limit);
  if (direct) {
    // Row j: z_j E_j - sum_{i in S} z_i q_ij = start_j.
    std::vector<Eigen::Triplet<double>> t;
    Eigen::VectorXd b(m);
    for (int lj = 0; lj < m; ++lj) {
      const int j = members[static_cast<std::size_t>(lj)];
      b[lj] = start[static_cast<std::size_t>(j)];
      t.emplace_back(lj, lj, exit[j]);
      for (int k = outer[j]; k < outer[j + 1]; ++k) {
        const int li = local[static_cast<std::size_t>(inner[k])];
        if (li >= 0) t.emplace_back(lj, li, -values[k]);
      }
    }
    Eigen::SparseMatrix<double> a(m, m);
    a.setFromTriplets(t.begin(), t.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(a);
    if (lu.info() != Eigen::Success) {
      throw std::runtime_error("sparse LU of the sojourn-time equations failed: " +
                               lu.lastErrorMessage());
    }
    const Eigen::VectorXd x = lu.solve(b);
    for (int lj = 0; lj < m; ++lj) {
      z[static_cast<std::size_t>(members[static_cast<std::size_t>(lj)])] = std::max(0.0, x[lj]);
    }
    return z;
  }
  ProgressTimer timer(options);
  for (long long it = 1; it <= options.max_iterations; ++it) {
    double change = 0.0;
    double* zs = z.data();
    for (int j : members) {
      double flow = start[static_cast<std::size_t>(j)];
      for (int k = outer[j]; k < outer[j + 1]; ++k) {
        if (in_set[static_cast<std::size_t>(inner[k])]) flow += zs[inner[k]] * values[k];
      }
      const double v = flow / exit[j];
      if (v > 0.0) change = std::max(change, std::abs(v - zs[j]) / v);
      zs[j] = v;
    }
    timer.Tick("sojourn", it, change);
    if (change <= options.tolerance) {
      *iterations = it;
      return z;
    }
  }
  throw std::runtime_error("gauss-seidel on the sojourn times did not converge in " +
                           std::to_string(options.max_iterations) + " sweeps");
}

Ctmc SubChain(const Ctmc& ctmc, const std::vector<int>& states) {
  const int m = static_cast<int>(states.size());
  std::vector<int> local(static_cast<std::size_t>(ctmc.num_states()), -1);
  for (int k = 0; k < m; ++k)
    local[static_cast<std::size_t>(states[static_cast<std::size_t>(k)])] = k;
  const int* outer = ctmc.rates.col_starts.data();
  const int* inner = ctmc.rates.row_index.data();
  const double* values = ctmc.rates.value.data();
  Ctmc sub;
  sub.exit_rates.resize(static_cast<std::size_t>(m));
  sub.rates.col_starts.assign(static_cast<std::size_t>(m) + 1, 0);
  std::vector<std::pair<int, double>> column;
  for (int lj = 0; lj < m; ++lj) {
    const int j = states[static_cast<std::size_t>(lj)];
    sub.exit_rates[static_cast<std::size_t>(lj)] = ctmc.exit_rates[static_cast<std::size_t>(j)];
    column.clear();
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      const int li = local[static_cast<std::size_t>(inner[k])];
      if (li >= 0) column.emplace_back(li, values[k]);
    }
    std::sort(column.begin(), column.end());  // renumbering may reorder the rows
    for (const auto& [li, rate] : column) {
      sub.rates.row_index.push_back(li);
      sub.rates.value.push_back(rate);
    }
    sub.rates.col_starts[static_cast<std::size_t>(lj) + 1] =
        static_cast<int>(sub.rates.value.size());
  }
  sub.initial.assign(static_cast<std::size_t>(m), 1.0 / m);
  return sub;
}

}  // namespace petrel::cortex::gspn_internal
