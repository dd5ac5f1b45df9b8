#include "ctmc_solvers.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <utility>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseLU>

#include "ctmc_kernels.h"

namespace petrel::cortex::gspn_internal {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kAutoOmega = 1.2;
// kAuto starts with Gauss-Seidel when less jump probability per state than
// this leads against the state order (FlowAgainst()): 0.04 on the polling
// system in its marking order, 0.25 in its explored one, 0.27 on Kanban.
constexpr double kNearlyForward = 0.1;

class ProgressTimer {
 public:
  explicit ProgressTimer(const SteadyStateOptions& options) : options_(options) {}
  void Tick(const char* phase, const char* method, long long iteration, double change,
            double residual = -1.0) {
    if (!options_.progress) return;
    const auto now = Clock::now();
    if (now - last_ < std::chrono::milliseconds(options_.progress_period_ms)) return;
    last_ = now;
    SolverProgress p;
    p.phase = phase;
    p.method = method;
    p.iteration = iteration;
    p.change = change;
    p.residual = residual;
    p.target = options_.tolerance;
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

std::string Scientific(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.3g", v);
  return buffer;
}

StationaryResult SolveDirect(const Ctmc& ctmc) {
  // Q^T pi = 0 with the last equation replaced by sum(pi) = 1.
  const int n = ctmc.num_states();
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(ctmc.num_edges() + 2 * n));
  const int* outer = ctmc.rates.col_starts.data();
  const int* inner = ctmc.rates.row_index.data();
  for (int j = 0; j < n - 1; ++j) {
    t.emplace_back(j, j, -ctmc.exit_rates[static_cast<std::size_t>(j)]);
    for (int k = outer[j]; k < outer[j + 1]; ++k) t.emplace_back(j, inner[k], ctmc.rates.rate(k));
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

/// How one iterative method's attempt ended.
enum class Ending { kConverged, kDiverged, kStalled, kOutOfIterations };

/// The state shared by the methods kAuto tries in turn: the best vector so
/// far (by residual), the sweeps spent, the residual target.
class IterativeSolve {
 public:
  IterativeSolve(const Ctmc& ctmc, const SteadyStateOptions& options)
      : ctmc_(ctmc),
        options_(options),
        codes_(ctmc),
        timer_(options),
        max_exit_(*std::max_element(ctmc.exit_rates.begin(), ctmc.exit_rates.end())),
        x_(Eigen::VectorXd::Constant(ctmc.num_states(), 1.0 / ctmc.num_states())),
        bounds_(Blocks(ctmc, options)) {}

  /// Gauss-Seidel (SOR with @p omega) from the current vector. With
  /// @p may_give_up, returns kDiverged as soon as a sweep changes the
  /// solution ten times more than the best sweep did (over-relaxation that
  /// does not contract) and kStalled when the residual has not halved over
  /// options.stall_window sweeps; without, it goes on (saying once that it
  /// stalls) until it converges or runs out of sweeps.
  Ending GaussSeidel(double omega, bool may_give_up) {
    const std::string name = SorName(omega);
    method_ = name;
    const int n = ctmc_.num_states();
    Normalize();
    if (bounds_.size() > 2) old_ = x_;
    double best_change = std::numeric_limits<double>::infinity();
    // best[k]: the best residual after k * kCheckEvery sweeps of this attempt;
    // residual: the last one computed (what progress reports between checks).
    double residual = Residual();
    std::vector<double> best{residual};
    bool told = false;
    for (long long sweep = 1; iterations_ < options_.max_iterations; ++sweep) {
      ++iterations_;
      const double change = SweepOnce(omega);
      if (may_give_up && omega != 1.0 && sweep > 10 && !(change <= 10.0 * best_change)) {
        Notice(name + " diverges (a sweep changed the solution " + Scientific(change) +
               " against " + Scientific(best_change) + " at best) after " + std::to_string(sweep) +
               " sweeps");
        return Ending::kDiverged;
      }
      best_change = std::min(best_change, change);
      // Converged when the sweep changed no probability by more than the
      // tolerance (relative; PRISM's criterion) and the residual is within it
      // too: the residual alone stops early on chains whose rates differ by
      // orders of magnitude (1e-9 off on Kanban at a residual of 1e-12).
      if (sweep % kCheckEvery == 0 || change <= options_.tolerance || n < 64) {
        residual = Residual();
        if (change <= options_.tolerance && residual <= options_.tolerance) {
          return Ending::kConverged;
        }
        if (sweep % kCheckEvery == 0) {
          best.push_back(std::min(best.back(), residual));
          const std::size_t window =
              static_cast<std::size_t>(std::max(1, options_.stall_window / kCheckEvery));
          if (best.size() > window && best.back() > 0.5 * best[best.size() - 1 - window]) {
            const std::string what = name + " stalls: its residual ||pi Q||/max exit " +
                                     Scientific(best.back()) + " has not halved in " +
                                     std::to_string(window * kCheckEvery) + " sweeps (after " +
                                     std::to_string(sweep) + ")";
            if (may_give_up) {
              Notice(what);
              return Ending::kStalled;
            }
            if (!told) Notice(what + "; --method auto would move to another method");
            told = true;
          }
        }
      }
      timer_.Tick("steady", method_.c_str(), iterations_, change, residual);
    }
    return Ending::kOutOfIterations;
  }

  /// BiCGSTAB with a diagonal (Jacobi) preconditioner on Q^T x = 0 with x_0
  /// fixed at 1: the generator without state 0's row and column, nonsingular
  /// for an irreducible chain. Starts from the current vector; keeps its
  /// answer only if it lowers the residual. (An incomplete LU converges in
  /// fewer steps but its factorization took 100 s and 1 GB on the 737 280
  /// states of the polling system; docs/measurements-gspn.md.)
  Ending Krylov() {
    method_ = "bicgstab";
    const int n = ctmc_.num_states();
    const int m = n - 1;
    const int* outer = ctmc_.rates.col_starts.data();
    const int* inner = ctmc_.rates.row_index.data();
    Normalize();
    // Row j - 1 of the reduced system is column j of Q (the flow into j).
    Eigen::SparseMatrix<double, Eigen::RowMajor> a(m, m);
    a.reserve(Eigen::VectorXi::Constant(m, 1) + Eigen::Map<const Eigen::VectorXi>(outer + 2, m) -
              Eigen::Map<const Eigen::VectorXi>(outer + 1, m));
    Eigen::VectorXd b = Eigen::VectorXd::Zero(m);
    for (int j = 1; j < n; ++j) {
      bool diagonal = false;
      for (int k = outer[j]; k < outer[j + 1]; ++k) {
        const int i = inner[k];
        if (i == 0) {
          b[j - 1] -= ctmc_.rates.rate(k);
          continue;
        }
        if (!diagonal && i > j) {
          a.insert(j - 1, j - 1) = -ctmc_.exit_rates[static_cast<std::size_t>(j)];
          diagonal = true;
        }
        a.insert(j - 1, i - 1) = ctmc_.rates.rate(k);
      }
      if (!diagonal) a.insert(j - 1, j - 1) = -ctmc_.exit_rates[static_cast<std::size_t>(j)];
    }
    a.makeCompressed();
    Eigen::BiCGSTAB<Eigen::SparseMatrix<double, Eigen::RowMajor>,
                    Eigen::DiagonalPreconditioner<double>>
        solver;

    solver.setTolerance(options_.tolerance * 1e-2);
    const long long steps =
        std::min<long long>(std::max<long long>(options_.max_iterations - iterations_, 1), 2000);
    solver.setMaxIterations(static_cast<Eigen::Index>(steps));
    solver.compute(a);
    Eigen::VectorXd guess = x_.tail(m) / std::max(x_[0], 1e-300);
    const Eigen::VectorXd y = solver.solveWithGuess(b, guess);
    iterations_ += solver.iterations();
    Eigen::VectorXd candidate(n);
    candidate[0] = 1.0;
    candidate.tail(m) = y;
    for (int i = 0; i < n; ++i) candidate[i] = std::max(0.0, candidate[i]);
    const double total = candidate.sum();
    if (!(total > 0.0) || !std::isfinite(total)) {
      Notice("bicgstab: no usable vector after " + std::to_string(solver.iterations()) + " steps");
      return Ending::kDiverged;
    }
    candidate /= total;
    const double before = Residual();
    const double after = codes_.Residual(ctmc_, candidate.data()) / max_exit_;
    timer_.Tick("steady", "bicgstab", iterations_, 0.0, after);
    if (after < before) x_ = std::move(candidate);
    if (after <= options_.tolerance) return Ending::kConverged;
    Notice("bicgstab: residual " + Scientific(after) + " after " +
           std::to_string(solver.iterations()) +
           " steps; Gauss-Seidel goes on from the best vector");
    return Ending::kStalled;
  }

  /// Appends the method just run to the path of methods tried.
  void Abandon() { path_ += method_ + " > "; }

  StationaryResult Result() {
    StationaryResult r;
    Normalize();
    r.residual = codes_.Residual(ctmc_, x_.data());
    r.pi = std::move(x_);
    r.iterations = iterations_;
    r.method = path_ + method_;
    return r;
  }

  [[noreturn]] void Fail() const {
    throw std::runtime_error(path_ + method_ + " did not converge in " +
                             std::to_string(options_.max_iterations) +
                             " sweeps (raise --max-iterations or try another --method)");
  }

 private:
  static constexpr int kCheckEvery = 10;

  /// The block boundaries: bounds_[b] to bounds_[b + 1] for block b, each
  /// with about the same number of edges, one block per thread.
  static std::vector<int> Blocks(const Ctmc& ctmc, const SteadyStateOptions& options) {
    const int n = ctmc.num_states();
    int threads = options.threads;
    if (threads <= 0) threads = std::min(2, static_cast<int>(std::thread::hardware_concurrency()));
    if (n < options.parallel_states) threads = 1;
    threads = std::max(1, std::min(threads, n));
    std::vector<int> bounds{0};
    const int* outer = ctmc.rates.col_starts.data();
    for (int b = 1; b < threads; ++b) {
      const long long edges = ctmc.num_edges() * b / threads;
      const int j = static_cast<int>(std::lower_bound(outer, outer + n, edges) - outer);
      if (j > bounds.back() && j < n) bounds.push_back(j);
    }
    bounds.push_back(n);
    return bounds;
  }

  /// Runs body(b) for every block b, block 0 on this thread, the others each
  /// on a thread of its own (or here, if no thread can be started).
  template <class Body>
  void OnBlocks(Body&& body) const {
    const int blocks = static_cast<int>(bounds_.size()) - 1;
    std::vector<std::thread> others;
    int b = 1;
    try {
      for (; b < blocks; ++b) others.emplace_back([&body, b] { body(b); });
    } catch (const std::system_error&) {
      for (; b < blocks; ++b) body(b);
    }
    body(0);
    for (std::thread& t : others) t.join();
  }

  /// One sweep of the current vector, normalized after it; returns its
  /// largest relative change. With several blocks, each is swept on its own
  /// thread in Gauss-Seidel order and reads the other blocks' values of the
  /// previous sweep (old_): Jacobi between the blocks.
  double SweepOnce(double omega) {
    double* x = x_.data();
    const int blocks = static_cast<int>(bounds_.size()) - 1;
    if (blocks == 1) {
      const RateCodes::SweepResult r = codes_.Sweep(ctmc_, x, x, omega, 0, ctmc_.num_states());
      // A sweep is linear in x: its relative changes do not depend on the
      // scale, so x_ is normalized only when it is read (a pass over n values
      // saved per sweep), or when its scale strays.
      total_ = r.sum;
      if (!(std::abs(total_) > 1e-100 && std::abs(total_) < 1e100)) Normalize();
      return r.change;
    }
    std::vector<RateCodes::SweepResult> parts(static_cast<std::size_t>(blocks));
    const double* old = old_.data();
    OnBlocks([&](int b) {
      parts[static_cast<std::size_t>(b)] =
          codes_.Sweep(ctmc_, x, old, omega, bounds_[static_cast<std::size_t>(b)],
                       bounds_[static_cast<std::size_t>(b) + 1]);
    });
    double sum = 0.0;
    double change = 0.0;
    for (const RateCodes::SweepResult& r : parts) {
      sum += r.sum;
      change = std::max(change, r.change);
    }
    double* keep = old_.data();
    OnBlocks([&](int b) {
      for (int i = bounds_[static_cast<std::size_t>(b)];
           i < bounds_[static_cast<std::size_t>(b) + 1]; ++i) {
        keep[i] = x[i] /= sum;
      }
    });
    return change;
  }

  /// x_ /= its sum, if not done since the last sweep.
  void Normalize() {
    if (total_ != 1.0) x_ /= total_;
    total_ = 1.0;
  }

  /// ||x Q||_inf / max exit of the current vector, normalized (by blocks, in
  /// parallel).
  double Residual() {
    Normalize();
    const int blocks = static_cast<int>(bounds_.size()) - 1;
    if (blocks == 1) return codes_.Residual(ctmc_, x_.data()) / max_exit_;
    std::vector<double> parts(static_cast<std::size_t>(blocks));
    OnBlocks([&](int b) {
      parts[static_cast<std::size_t>(b)] =
          codes_.Residual(ctmc_, x_.data(), bounds_[static_cast<std::size_t>(b)],
                          bounds_[static_cast<std::size_t>(b) + 1]);
    });
    return *std::max_element(parts.begin(), parts.end()) / max_exit_;
  }
  void Notice(const std::string& what) const {
    if (options_.notice) options_.notice(what);
  }

  const Ctmc& ctmc_;
  const SteadyStateOptions& options_;
  const RateCodes codes_;
  ProgressTimer timer_;
  const double max_exit_;
  Eigen::VectorXd x_;
  double total_ = 1.0;  // the sum of x_: 1 once normalized
  const std::vector<int> bounds_;
  Eigen::VectorXd old_;  // with several blocks: x_ as the last sweep left it
  long long iterations_ = 0;
  std::string method_;
  std::string path_;
};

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
  IterativeSolve solve(ctmc, options);
  if (options.method == SteadyStateMethod::kGaussSeidel) {
    if (solve.GaussSeidel(options.omega, false) != Ending::kConverged) solve.Fail();
    return solve.Result();
  }
  // kAuto: SOR(1.2) halves the sweeps on Kanban; Gauss-Seidel contracts where
  // over-relaxation does not; BiCGSTAB holds on stiff chains where both stall;
  // the last Gauss-Seidel polishes the best vector until it converges. In an
  // order that nearly no jump leads against, Gauss-Seidel is close to a
  // forward substitution and over-relaxing it overshoots (the polling system
  // in its marking order: SOR(1.2) stalls for 50 sweeps, Gauss-Seidel
  // converges in 47), so it goes first.
  const bool forward = FlowAgainst(ctmc, [](int i, int j) { return i > j; }) < kNearlyForward;
  if (!forward) {
    if (solve.GaussSeidel(kAutoOmega, true) == Ending::kConverged) return solve.Result();
    solve.Abandon();
  }
  if (solve.GaussSeidel(1.0, true) == Ending::kConverged) return solve.Result();
  solve.Abandon();
  // BiCGSTAB stops on the residual alone; Gauss-Seidel then checks the change
  // (and polishes) from its vector.
  solve.Krylov();
  solve.Abandon();
  if (solve.GaussSeidel(1.0, false) != Ending::kConverged) solve.Fail();
  return solve.Result();
}

std::vector<double> SolveSojourn(const Ctmc& ctmc, const std::vector<char>& in_set,
                                 const std::vector<double>& start,
                                 const SteadyStateOptions& options, long long* iterations) {
  const int n = ctmc.num_states();
  const int* outer = ctmc.rates.col_starts.data();
  const int* inner = ctmc.rates.row_index.data();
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
        if (li >= 0) t.emplace_back(lj, li, -ctmc.rates.rate(k));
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
        if (in_set[static_cast<std::size_t>(inner[k])]) flow += zs[inner[k]] * ctmc.rates.rate(k);
      }
      const double v = flow / exit[j];
      if (v > 0.0) change = std::max(change, std::abs(v - zs[j]) / v);
      zs[j] = v;
    }
    timer.Tick("sojourn", "gauss-seidel", it, change);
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
  const RateMatrix& q = ctmc.rates;
  const bool coded = q.coded();
  Ctmc sub;
  sub.exit_rates.resize(static_cast<std::size_t>(m));
  sub.initial.resize(static_cast<std::size_t>(m));
  sub.rates.col_starts.assign(static_cast<std::size_t>(m) + 1, 0);
  if (coded) sub.rates.table = q.table;
  if (m == ctmc.num_states()) {  // a renumbering: as many edges
    sub.rates.row_index.reserve(static_cast<std::size_t>(q.non_zeros()));
    sub.rates.code8.reserve(q.code8.size());
    sub.rates.code16.reserve(q.code16.size());
    sub.rates.value.reserve(q.value.size());
  }
  std::vector<std::pair<int, int>> column;  // (local row, edge in ctmc)
  for (int lj = 0; lj < m; ++lj) {
    const int j = states[static_cast<std::size_t>(lj)];
    sub.exit_rates[static_cast<std::size_t>(lj)] = ctmc.exit_rates[static_cast<std::size_t>(j)];
    sub.initial[static_cast<std::size_t>(lj)] = ctmc.initial[static_cast<std::size_t>(j)];
    column.clear();
    for (int k = q.col_starts[static_cast<std::size_t>(j)];
         k < q.col_starts[static_cast<std::size_t>(j) + 1]; ++k) {
      const int li = local[static_cast<std::size_t>(q.row_index[static_cast<std::size_t>(k)])];
      if (li >= 0) column.emplace_back(li, k);
    }
    std::sort(column.begin(), column.end());  // renumbering may reorder the rows
    for (const auto& [li, k] : column) {
      sub.rates.row_index.push_back(li);
      const auto e = static_cast<std::size_t>(k);
      if (!q.code8.empty()) {
        sub.rates.code8.push_back(q.code8[e]);
      } else if (!q.code16.empty()) {
        sub.rates.code16.push_back(q.code16[e]);
      } else {
        sub.rates.value.push_back(q.value[e]);
      }
    }
    sub.rates.col_starts[static_cast<std::size_t>(lj) + 1] =
        static_cast<int>(sub.rates.row_index.size());
  }
  return sub;
}

}  // namespace petrel::cortex::gspn_internal
