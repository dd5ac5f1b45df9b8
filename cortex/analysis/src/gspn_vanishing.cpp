#include "gspn_vanishing.h"

#include <algorithm>
#include <string>

#include <Eigen/Dense>
#include <Eigen/SparseLU>

namespace petrel::cortex::gspn_internal {

void VanishingResolver::Grow() {
  const std::size_t n = context_->vanishing.size();
  if (begin_.size() >= n) return;
  begin_.resize(n, kUnresolved);
  end_.resize(n, kUnresolved);
  order_.resize(n, -1);
  low_.resize(n, -1);
  on_stack_.resize(n, 0);
}

std::vector<VanishingResolver::Successor> VanishingResolver::Successors(std::uint32_t v) {
  const CompiledGspn& net = *context_->net;
  tokens_.resize(static_cast<std::size_t>(net.num_places()));
  next_.resize(static_cast<std::size_t>(net.num_places()));
  context_->codec.Unpack(context_->vanishing.state(v), tokens_.data());
  std::vector<Successor> out;
  double total = 0.0;
  std::vector<int> chosen(net.immediates().size());
  chosen.resize(net.RacingImmediates(tokens_.data(), chosen.data(), &total));
  if (!(total > 0.0)) {
    throw GspnError("the immediate transitions enabled in marking " + net.Format(tokens_.data()) +
                    " all have weight 0 (expected a positive weight sum)");
  }
  for (int i : chosen) {
    const CompiledGspn::Transition& t = net.transitions()[static_cast<std::size_t>(i)];
    if (t.weight == 0.0) continue;
    net.Fire(t, tokens_.data(), next_.data());
    Successor s{};
    s.probability = t.weight / total;
    if (net.Vanishing(next_.data())) {
      bool inserted = false;
      s.tangible = false;
      s.index = context_->VanishingIndex(next_.data(), &inserted);
    } else {
      s.tangible = true;
      s.index = context_->TangibleIndex(next_.data());
    }
    out.push_back(s);
  }
  return out;
}

std::pair<const VanishingResolver::Entry*, const VanishingResolver::Entry*>
VanishingResolver::Resolve(const int* tokens) {
  bool inserted = false;
  const std::uint32_t root = context_->VanishingIndex(tokens, &inserted);
  Grow();
  if (!resolved(root)) {
    // Tarjan's algorithm over the vanishing graph, iteratively.
    struct Frame {
      std::uint32_t v;
      std::vector<Successor> successors;
      std::size_t next = 0;
    };
    std::vector<Frame> frames;
    std::vector<std::uint32_t> stack;
    std::int64_t counter = 0;
    auto push = [&](std::uint32_t v) {
      Grow();
      order_[v] = low_[v] = counter++;
      stack.push_back(v);
      on_stack_[v] = 1;
      frames.push_back(Frame{v, Successors(v), 0});
      Grow();
    };
    push(root);
    while (!frames.empty()) {
      Frame& f = frames.back();
      if (f.next < f.successors.size()) {
        const Successor s = f.successors[f.next++];
        if (s.tangible || resolved(s.index)) continue;
        if (order_[s.index] < 0) {
          push(s.index);
        } else if (on_stack_[s.index]) {
          low_[f.v] = std::min(low_[f.v], order_[s.index]);
        }
        continue;
      }
      const std::uint32_t v = f.v;
      successors_[v] = std::move(f.successors);
      frames.pop_back();
      if (!frames.empty()) {
        low_[frames.back().v] = std::min(low_[frames.back().v], low_[v]);
      }
      if (low_[v] != order_[v]) continue;
      std::vector<std::uint32_t> members;
      std::uint32_t w;
      do {
        w = stack.back();
        stack.pop_back();
        on_stack_[w] = 0;
        members.push_back(w);
      } while (w != v);
      ResolveComponent(members);
      for (std::uint32_t m : members) successors_.erase(m);
    }
  }
  return {pool_.data() + begin_[root], pool_.data() + end_[root]};
}

void VanishingResolver::ResolveSingle(std::uint32_t v, const std::vector<Successor>& successors) {
  scratch_.clear();
  for (const Successor& s : successors) {
    if (s.tangible) {
      scratch_.push_back({s.index, s.probability});
    } else {
      for (std::uint64_t k = begin_[s.index]; k < end_[s.index]; ++k) {
        scratch_.push_back({pool_[k].state, s.probability * pool_[k].probability});
      }
    }
  }
  std::sort(scratch_.begin(), scratch_.end(),
            [](const Entry& a, const Entry& b) { return a.state < b.state; });
  begin_[v] = pool_.size();
  for (const Entry& e : scratch_) {
    if (pool_.size() > begin_[v] && pool_.back().state == e.state) {
      pool_.back().probability += e.probability;
    } else {
      pool_.push_back(e);
    }
  }
  end_[v] = pool_.size();
}

void VanishingResolver::ResolveComponent(const std::vector<std::uint32_t>& members) {
  if (members.size() == 1) {
    const std::vector<Successor>& succ = successors_[members[0]];
    const bool self_loop = std::any_of(succ.begin(), succ.end(), [&](const Successor& s) {
      return !s.tangible && s.index == members[0];
    });
    if (!self_loop) {
      ResolveSingle(members[0], succ);
      return;
    }
  }
  // x_u = sum_{w in C} p_uw x_w + b_u, i.e. (I - P_CC) X = B.
  std::unordered_map<std::uint32_t, int> local;
  for (std::size_t i = 0; i < members.size(); ++i) local[members[i]] = static_cast<int>(i);
  std::unordered_map<std::uint32_t, int> column;  // tangible index -> column of B
  std::vector<std::uint32_t> targets;
  auto column_of = [&](std::uint32_t state) {
    auto [it, fresh] = column.emplace(state, static_cast<int>(targets.size()));
    if (fresh) targets.push_back(state);
    return it->second;
  };
  const int s = static_cast<int>(members.size());
  std::vector<Eigen::Triplet<double>> a;
  std::vector<Eigen::Triplet<double>> b;
  bool escapes = false;
  for (int i = 0; i < s; ++i) {
    a.emplace_back(i, i, 1.0);
    for (const Successor& x : successors_[members[static_cast<std::size_t>(i)]]) {
      if (!x.tangible && local.count(x.index)) {
        a.emplace_back(i, local[x.index], -x.probability);
        continue;
      }
      escapes = true;
      if (x.tangible) {
        b.emplace_back(i, column_of(x.index), x.probability);
      } else {
        for (std::uint64_t k = begin_[x.index]; k < end_[x.index]; ++k) {
          b.emplace_back(i, column_of(pool_[k].state), x.probability * pool_[k].probability);
        }
      }
    }
  }
  if (!escapes) ThrowInescapable(members);
  const int k = static_cast<int>(targets.size());
  Eigen::MatrixXd x;
  if (s <= 400) {
    Eigen::MatrixXd dense_a = Eigen::MatrixXd::Zero(s, s);
    for (const auto& t : a) dense_a(t.row(), t.col()) += t.value();
    Eigen::MatrixXd dense_b = Eigen::MatrixXd::Zero(s, k);
    for (const auto& t : b) dense_b(t.row(), t.col()) += t.value();
    x = dense_a.partialPivLu().solve(dense_b);
  } else {
    if (static_cast<double>(s) * k > 5e7) {
      throw GspnError("a loop of immediate transitions through " + std::to_string(s) +
                      " vanishing markings leading to " + std::to_string(k) +
                      " tangible markings is too large to eliminate");
    }
    Eigen::SparseMatrix<double> sparse_a(s, s);
    sparse_a.setFromTriplets(a.begin(), a.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(sparse_a);
    if (lu.info() != Eigen::Success) ThrowInescapable(members);
    Eigen::MatrixXd dense_b = Eigen::MatrixXd::Zero(s, k);
    for (const auto& t : b) dense_b(t.row(), t.col()) += t.value();
    x = lu.solve(dense_b);
  }
  for (int i = 0; i < s; ++i) {
    const std::uint32_t v = members[static_cast<std::size_t>(i)];
    begin_[v] = pool_.size();
    double sum = 0.0;
    for (int c = 0; c < k; ++c) {
      if (x(i, c) > 0.0) sum += x(i, c);
    }
    for (int c = 0; c < k; ++c) {
      if (x(i, c) > 0.0) pool_.push_back({targets[static_cast<std::size_t>(c)], x(i, c) / sum});
    }
    std::sort(pool_.begin() + static_cast<std::ptrdiff_t>(begin_[v]), pool_.end(),
              [](const Entry& l, const Entry& r) { return l.state < r.state; });
    end_[v] = pool_.size();
  }
}

void VanishingResolver::ThrowInescapable(const std::vector<std::uint32_t>& members) {
  const CompiledGspn& net = *context_->net;
  std::vector<int> tokens(static_cast<std::size_t>(net.num_places()));
  std::string list;
  const std::size_t shown = std::min<std::size_t>(members.size(), 6);
  for (std::size_t i = 0; i < shown; ++i) {
    context_->codec.Unpack(context_->vanishing.state(members[i]), tokens.data());
    list += (i > 0 ? ", " : "") + net.Format(tokens.data());
  }
  if (shown < members.size()) list += ", ... (" + std::to_string(members.size() - shown) + " more)";
  throw GspnError("inescapable loop of immediate transitions through " +
                  std::to_string(members.size()) + " vanishing marking" +
                  (members.size() == 1 ? "" : "s") + ": " + list +
                  " (time cannot advance; give the loop an exit or make one transition timed)");
}

}  // namespace petrel::cortex::gspn_internal
