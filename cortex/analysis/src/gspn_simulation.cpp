#include "petrel/cortex/analysis/gspn_simulation.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <limits>
#include <mutex>
#include <random>
#include <stdexcept>
#include <thread>

#include "gspn_compiled_net.h"
#include "petrel/cortex/analysis/gspn_analysis.h"

namespace petrel::cortex {
namespace {

using gspn_internal::CompiledGspn;
using Clock = std::chrono::steady_clock;

// A measure resolved to indices of the compiled net.
struct SimMeasure {
  MeasureKind kind = MeasureKind::kTokens;
  int place = 0;
  int timed_slot = -1;  // kThroughput: position of the transition in timed()
  std::vector<MeasureCondition> conditions;
};

std::vector<SimMeasure> Resolve(const std::vector<Measure>& measures,
                                const CompiledGspn& compiled) {
  std::vector<SimMeasure> out;
  for (const Measure& m : measures) {
    SimMeasure s;
    s.kind = m.kind;
    if (m.kind == MeasureKind::kTokens) s.place = m.place.value();
    if (m.kind == MeasureKind::kProbability) s.conditions = m.conditions;
    if (m.kind == MeasureKind::kThroughput) {
      const int index = compiled.index_of(m.transition.value());
      const auto& timed = compiled.timed();
      const auto it = std::find(timed.begin(), timed.end(), index);
      if (it == timed.end()) {
        throw std::invalid_argument("measure '" + m.name + "': transition [" +
                                    compiled.Name(compiled.transitions()[index]) +
                                    "] is immediate: it has no firing rate in a tangible marking");
      }
      s.timed_slot = static_cast<int>(it - timed.begin());
    }
    out.push_back(std::move(s));
  }
  return out;
}

// The per-run random stream: a splitmix64 of (seed, run) seeds a 64-bit
// Mersenne Twister, so a run's draws depend on nothing else.
std::uint64_t SplitMix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

double Uniform(std::mt19937_64& rng) {  // in (0, 1]
  return (static_cast<double>(rng() >> 11) + 1.0) * 0x1.0p-53;
}

// What one run observed: its measures at the transient times and each
// batch's time average.
struct RunResult {
  std::vector<double> transient;  // times x measures
  std::vector<double> batches;    // batches x measures
  std::uint64_t events = 0;
  std::uint64_t immediates = 0;
};

class Runner {
 public:
  Runner(const CompiledGspn& net, const std::vector<SimMeasure>& measures,
         const SimulationRequest& request, double warmup)
      : net_(net),
        measures_(measures),
        request_(request),
        warmup_(warmup),
        batch_length_((request.until - warmup) / request.batches),
        tokens_(static_cast<std::size_t>(net.num_places())),
        next_(tokens_.size()),
        rates_(net.timed().size()),
        values_(measures.size()),
        chosen_(net.immediates().size()) {
    const Marking initial = net.net().initial_marking();
    initial_.assign(initial.tokens().begin(), initial.tokens().end());
  }

  /// Simulates run @p run into @p out; publishes its model time in @p clock.
  void Run(long long run, RunResult* out, std::atomic<double>* clock,
           const std::atomic<bool>& stop) {
    std::mt19937_64 rng(SplitMix(request_.seed ^ SplitMix(static_cast<std::uint64_t>(run))));
    const std::size_t m = measures_.size();
    out->transient.assign(request_.times.size() * m, 0.0);
    out->batches.assign(request_.steady ? static_cast<std::size_t>(request_.batches) * m : 0, 0.0);
    tokens_ = initial_;
    double t = 0.0;
    std::size_t next_time = 0;
    ResolveImmediates(rng, out);
    for (std::uint64_t step = 0;; ++step) {
      const double total = Rates();
      const double dwell =
          total > 0.0 ? -std::log(Uniform(rng)) / total : std::numeric_limits<double>::infinity();
      const double t_next = t + dwell;
      Values();
      while (next_time < request_.times.size() && request_.times[next_time] < t_next) {
        std::copy(values_.begin(), values_.end(), out->transient.begin() + next_time * m);
        ++next_time;
      }
      if (request_.steady) Accumulate(t, std::min(t_next, request_.until), out);
      if (t_next >= request_.until) break;
      // The transition that fires, in proportion to the rates.
      // (Rounding can leave pick above the last rates: the last enabled one fires.)
      double pick = Uniform(rng) * total;
      std::size_t k = 0, last_enabled = 0;
      for (; k < rates_.size(); ++k) {
        if (rates_[k] == 0.0) continue;
        last_enabled = k;
        if (pick <= rates_[k]) break;
        pick -= rates_[k];
      }
      if (k == rates_.size()) k = last_enabled;
      const CompiledGspn::Transition& fired =
          net_.transitions()[static_cast<std::size_t>(net_.timed()[k])];
      net_.Fire(fired, tokens_.data(), next_.data());
      tokens_.swap(next_);
      ++out->events;
      t = t_next;
      ResolveImmediates(rng, out);
      if ((step & 4095u) == 0) {
        clock->store(t, std::memory_order_relaxed);
        if (stop.load(std::memory_order_relaxed)) return;
      }
    }
    clock->store(request_.until, std::memory_order_relaxed);
    if (request_.steady) {
      for (double& v : out->batches) v /= batch_length_;
    }
  }

 private:
  // Rates of the timed transitions in the current marking; their sum.
  double Rates() {
    double total = 0.0;
    const auto& timed = net_.timed();
    for (std::size_t k = 0; k < timed.size(); ++k) {
      const CompiledGspn::Transition& tr = net_.transitions()[static_cast<std::size_t>(timed[k])];
      const double r = net_.Enabled(tr, tokens_.data()) ? net_.FastRate(tr, tokens_.data()) : 0.0;
      rates_[k] = r;
      total += r;
    }
    return total;
  }

  void Values() {
    for (std::size_t i = 0; i < measures_.size(); ++i) {
      const SimMeasure& m = measures_[i];
      switch (m.kind) {
        case MeasureKind::kTokens: values_[i] = tokens_[static_cast<std::size_t>(m.place)]; break;
        case MeasureKind::kThroughput:
          values_[i] = rates_[static_cast<std::size_t>(m.timed_slot)];
          break;
        case MeasureKind::kProbability: {
          bool all = true;
          for (const MeasureCondition& c : m.conditions) {
            all = all && c.Holds(tokens_[static_cast<std::size_t>(c.place.value())]);
          }
          values_[i] = all ? 1.0 : 0.0;
          break;
        }
      }
    }
  }

  // Adds values_ * the overlap of [from, to) with each batch of [warmup, until).
  void Accumulate(double from, double to, RunResult* out) {
    from = std::max(from, warmup_);
    if (!(to > from)) return;
    const std::size_t m = measures_.size();
    const int last = request_.batches - 1;
    int b = std::min(last, static_cast<int>((from - warmup_) / batch_length_));
    while (from < to) {
      const double end = b == last ? to : std::min(to, warmup_ + (b + 1) * batch_length_);
      const double span = end - from;
      double* acc = out->batches.data() + static_cast<std::size_t>(b) * m;
      for (std::size_t i = 0; i < m; ++i) acc[i] += values_[i] * span;
      from = end;
      ++b;
    }
  }

  // Fires immediate transitions (highest priority first, a random switch by
  // weight among the enabled ones of that priority) until the marking is tangible.
  void ResolveImmediates(std::mt19937_64& rng, RunResult* out) {
    const auto& immediates = net_.immediates();
    if (immediates.empty()) return;
    for (long long chain = 0;; ++chain) {
      double total = 0.0;
      const std::size_t count = net_.RacingImmediates(tokens_.data(), chosen_.data(), &total);
      if (count == 0) return;
      if (!(total > 0.0)) {
        throw GspnError("the immediate transitions enabled in marking " +
                        net_.Format(tokens_.data()) +
                        " all have weight 0 (expected a positive weight sum)");
      }
      if (chain >= request_.max_immediate_chain) {
        throw GspnError("more than " + std::to_string(request_.max_immediate_chain) +
                        " immediate firings in a row, now in marking " +
                        net_.Format(tokens_.data()) + ": a loop of immediate transitions");
      }
      double pick = Uniform(rng) * total;
      std::size_t k = 0, last_positive = 0;
      for (; k < count; ++k) {
        const double w = net_.transitions()[static_cast<std::size_t>(chosen_[k])].weight;
        if (w == 0.0) continue;
        last_positive = k;
        if (pick <= w) break;
        pick -= w;
      }
      if (k == count) k = last_positive;
      net_.Fire(net_.transitions()[static_cast<std::size_t>(chosen_[k])], tokens_.data(),
                next_.data());
      tokens_.swap(next_);
      ++out->immediates;
    }
  }

  const CompiledGspn& net_;
  const std::vector<SimMeasure>& measures_;
  const SimulationRequest& request_;
  const double warmup_;
  const double batch_length_;
  std::vector<int> initial_;
  std::vector<int> tokens_;
  std::vector<int> next_;
  std::vector<double> rates_;
  std::vector<double> values_;
  std::vector<int> chosen_;
};

Estimate Summarize(const std::vector<double>& samples) {
  Estimate e;
  e.samples = static_cast<long long>(samples.size());
  if (samples.empty()) return e;
  double sum = 0.0;
  for (double v : samples) sum += v;
  e.mean = sum / static_cast<double>(samples.size());
  if (samples.size() < 2) {
    e.half_width = std::numeric_limits<double>::infinity();
    return e;
  }
  double squares = 0.0;
  for (double v : samples) squares += (v - e.mean) * (v - e.mean);
  const double variance = squares / static_cast<double>(samples.size() - 1);
  e.half_width = std::sqrt(variance / static_cast<double>(samples.size()));
  return e;
}

std::string Number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

void Check(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

// The regularized incomplete beta function I_x(a, b), by its continued
// fraction (modified Lentz), on the side where it converges fast.
double IncompleteBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  if (x > (a + 1.0) / (a + b + 2.0)) return 1.0 - IncompleteBeta(b, a, 1.0 - x);
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                                a * std::log(x) + b * std::log1p(-x)) /
                       a;
  constexpr double kTiny = 1e-300;
  double f = 1.0, c = 1.0, d = 0.0;
  for (int i = 0; i <= 400; ++i) {
    const int m = i / 2;
    double numerator;
    if (i == 0) {
      numerator = 1.0;
    } else if (i % 2 == 0) {
      numerator = (m * (b - m) * x) / ((a + 2.0 * m - 1.0) * (a + 2.0 * m));
    } else {
      numerator = -((a + m) * (a + b + m) * x) / ((a + 2.0 * m) * (a + 2.0 * m + 1.0));
    }
    d = 1.0 + numerator * d;
    if (std::abs(d) < kTiny) d = kTiny;
    d = 1.0 / d;
    c = 1.0 + numerator / c;
    if (std::abs(c) < kTiny) c = kTiny;
    const double cd = c * d;
    f *= cd;
    if (std::abs(1.0 - cd) < 1e-15) break;
  }
  return front * (f - 1.0);
}

// P(T <= t) for Student's t with @p dof degrees of freedom, t >= 0.
double StudentCdf(double t, double dof) {
  return 1.0 - 0.5 * IncompleteBeta(dof / 2.0, 0.5, dof / (dof + t * t));
}

}  // namespace

double StudentQuantile(double confidence, long long dof) {
  const double p = (1.0 + confidence) / 2.0;
  double lo = 0.0, hi = 1.0;
  while (StudentCdf(hi, static_cast<double>(dof)) < p) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (StudentCdf(mid, static_cast<double>(dof)) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

SimulationReport SimulateGspn(const ComposedNet& net, const SimulationRequest& request) {
  const std::vector<Measure> parsed = ParseMeasures(net, request.measures);
  Check(!parsed.empty(), "no measure given (expected at least one NAME=EXPR)");
  Check(request.until > 0.0 && std::isfinite(request.until), "until must be a finite time > 0");
  Check(request.steady || !request.times.empty(),
        "nothing to estimate (ask for transient times or the long run)");
  for (double t : request.times) {
    Check(t >= 0.0 && t <= request.until,
          "transient time " + Number(t) + " is outside [0, until = " + Number(request.until) + "]");
  }
  Check(std::is_sorted(request.times.begin(), request.times.end()),
        "transient times must be increasing");
  Check(request.runs >= 1, "runs must be >= 1");
  Check(request.confidence > 0.0 && request.confidence < 1.0, "confidence must be in (0, 1)");
  Check(request.batches >= 1, "batches must be >= 1");
  const double warmup = request.warmup < 0.0 ? request.until / 10.0 : request.warmup;
  Check(warmup < request.until, "the warm-up must end before until");
  Check(request.max_immediate_chain >= 1, "max_immediate_chain must be >= 1");

  const auto start = Clock::now();
  const CompiledGspn compiled(net.net);
  const std::vector<SimMeasure> measures = Resolve(parsed, compiled);
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int threads = static_cast<int>(std::min<long long>(
      request.runs, request.threads > 0 ? request.threads : static_cast<int>(cores)));

  std::vector<RunResult> results(static_cast<std::size_t>(request.runs));
  std::vector<std::atomic<double>> clocks(static_cast<std::size_t>(threads));
  for (auto& c : clocks) c.store(0.0);
  std::atomic<long long> next_run{0};
  std::atomic<long long> done{0};
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  std::mutex mutex;
  std::condition_variable finished;
  int running = threads;

  std::vector<std::thread> workers;
  for (int w = 0; w < threads; ++w) {
    workers.emplace_back([&, w] {
      try {
        Runner runner(compiled, measures, request, warmup);
        for (long long r; !stop && (r = next_run.fetch_add(1)) < request.runs;) {
          clocks[static_cast<std::size_t>(w)].store(0.0);
          runner.Run(r, &results[static_cast<std::size_t>(r)], &clocks[static_cast<std::size_t>(w)],
                     stop);
          clocks[static_cast<std::size_t>(w)].store(0.0);
          done.fetch_add(1);
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
      std::lock_guard<std::mutex> lock(mutex);
      --running;
      finished.notify_all();
    });
  }
  {
    std::unique_lock<std::mutex> lock(mutex);
    const auto period = std::chrono::milliseconds(std::max(1, request.progress_period_ms));
    while (!finished.wait_for(lock, period, [&] { return running == 0; })) {
      if (!request.progress) continue;
      SimulationProgress p;
      p.runs = request.runs;
      p.runs_done = done.load();
      p.simulated = static_cast<double>(p.runs_done) * request.until;
      for (const auto& c : clocks) p.simulated += c.load();
      p.total = static_cast<double>(request.runs) * request.until;
      p.seconds = std::chrono::duration<double>(Clock::now() - start).count();
      request.progress(p);
    }
  }
  for (std::thread& t : workers) t.join();
  if (error) std::rethrow_exception(error);

  SimulationReport report;
  for (const Measure& m : parsed) report.measure_names.push_back(m.name);
  report.times = request.times;
  report.runs = request.runs;
  report.threads = threads;
  const std::size_t m = measures.size();
  std::vector<double> samples;
  auto interval = [&](Estimate e) {
    if (e.samples >= 2) e.half_width *= StudentQuantile(request.confidence, e.samples - 1);
    return e;
  };
  for (std::size_t k = 0; k < request.times.size(); ++k) {
    std::vector<Estimate> row;
    for (std::size_t i = 0; i < m; ++i) {
      samples.clear();
      for (const RunResult& r : results) samples.push_back(r.transient[k * m + i]);
      row.push_back(interval(Summarize(samples)));
    }
    report.transient.push_back(std::move(row));
  }
  if (request.steady) {
    for (std::size_t i = 0; i < m; ++i) {
      samples.clear();
      for (const RunResult& r : results) {
        for (int b = 0; b < request.batches; ++b) {
          samples.push_back(r.batches[static_cast<std::size_t>(b) * m + i]);
        }
      }
      report.steady.push_back(interval(Summarize(samples)));
    }
  }
  for (const RunResult& r : results) {
    report.events += r.events;
    report.immediate_firings += r.immediates;
  }
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

}  // namespace petrel::cortex
