#include "progress.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "petrel/services/log.h"

namespace petrel::pnet {
namespace {

// One services::Progress per phase: a new phase (steady after transient,
// liveness after the search) starts its own count and estimate.
class Phases {
 public:
  services::Progress& For(const std::string& phase, std::uint64_t total) {
    if (!progress_ || phase != phase_ || total != total_) {
      phase_ = phase;
      total_ = total;
      progress_.emplace(phase, total);
    }
    return *progress_;
  }

 private:
  std::string phase_;
  std::uint64_t total_ = 0;
  std::optional<services::Progress> progress_;
};

}  // namespace

std::function<void(const cortex::StateSpaceProgress&)> StateSpaceReporter() {
  auto phases = std::make_shared<Phases>();
  return [phases](const cortex::StateSpaceProgress& p) {
    char detail[160];
    std::snprintf(detail, sizeof detail,
                  "%llu tangible markings found (%llu to expand), %llu vanishing, %llu edges",
                  static_cast<unsigned long long>(p.tangible),
                  static_cast<unsigned long long>(p.tangible - p.expanded),
                  static_cast<unsigned long long>(p.vanishing),
                  static_cast<unsigned long long>(p.edges));
    phases->For("state space: expanded", 0).Update(p.expanded, detail);
  };
}

std::function<void(const cortex::SolverProgress&)> SolverReporter(double tolerance) {
  struct State {
    Phases phases;
    std::string phase;
    long long first_sweep = 0;
    double first_log = 0.0, first_seconds = 0.0;
  };
  auto s = std::make_shared<State>();
  return [s, tolerance](const cortex::SolverProgress& p) {
    if (p.iterations > 0) {  // transient: a planned number of products
      s->phases.For(std::string(p.phase) + ": products", static_cast<std::uint64_t>(p.iterations))
          .Update(static_cast<std::uint64_t>(p.iteration));
      return;
    }
    // The steady state stops when both the residual and the change are within
    // the tolerance, the sojourn times on the change: the estimate follows the
    // quantity still above its target.
    const bool on_residual = p.residual >= 0.0 && p.residual > p.target;
    const double value = on_residual ? p.residual : p.change;
    const double target = on_residual ? p.target : tolerance;
    // A new estimate when the method or the deciding quantity changes.
    const std::string phase = std::string(p.phase) + " " + p.method + (on_residual ? " r" : " c");
    if (s->phase != phase || p.iteration < s->first_sweep || !(value > 0)) {
      s->phase = phase;
      s->first_sweep = p.iteration;
      s->first_log = value > 0 ? std::log(value) : 0.0;
      s->first_seconds = p.seconds;
    }
    char detail[200];
    int n = on_residual ? std::snprintf(detail, sizeof detail,
                                        "%s: residual ||pi Q||/max exit %.3g (stops at %.3g), "
                                        "largest relative change %.3g",
                                        p.method, value, target, p.change)
            : p.residual >= 0.0
                ? std::snprintf(detail, sizeof detail,
                                "%s: residual ||pi Q||/max exit %.3g (within %.3g), "
                                "largest relative change %.3g (stops at %.3g)",
                                p.method, p.residual, p.target, value, target)
                : std::snprintf(detail, sizeof detail,
                                "%s: largest relative change %.3g (stops at %.3g)", p.method, value,
                                target);
    const long long sweeps = p.iteration - s->first_sweep;
    if (sweeps >= 3 && value > target) {
      const double per_sweep = (std::log(value) - s->first_log) / sweeps;
      if (per_sweep < 0) {
        const double left = (std::log(target) - std::log(value)) / per_sweep;
        const double seconds = (p.seconds - s->first_seconds) / sweeps * left;
        std::snprintf(detail + n, sizeof detail - n, ", ETA %s (%.0f sweeps at this rate)",
                      services::FormatDuration(seconds).c_str(), left);
      } else {
        std::snprintf(detail + n, sizeof detail - n, ", not converging yet");
      }
    }
    s->phases.For(std::string(p.phase) + ": sweeps", 0)
        .Update(static_cast<std::uint64_t>(p.iteration), detail);
  };
}

std::function<void(const cortex::ReachabilityProgress&)> ReachabilityReporter() {
  auto phases = std::make_shared<Phases>();
  return [phases](const cortex::ReachabilityProgress& p) {
    const std::string phase = p.phase;
    if (phase == "liveness") {
      phases->For("reach: liveness", p.states).Update(p.done);
      return;
    }
    char detail[96];
    std::snprintf(detail, sizeof detail, "%llu states found (%llu to expand)",
                  static_cast<unsigned long long>(p.states),
                  static_cast<unsigned long long>(p.states - p.done));
    phases->For("reach: " + phase + " expanded", 0).Update(p.done, detail);
  };
}

}  // namespace petrel::pnet
