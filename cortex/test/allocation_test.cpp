// Tests for cortex/src/net_runtime.cpp and hierarchy_executor.cpp: ticks in
// steady state allocate nothing. This binary replaces the global operator new
// to count allocations.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "petrel/cortex/hierarchy_executor.h"
#include "petrel/cortex/net_executor.h"
#include "test_nets.h"

// Under a sanitizer its allocator owns new and delete: an allocation made in
// libstdc++ by the sanitizer's operator new and freed here by free() is a
// mismatch, and the count means nothing. The tests skip there.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define PETREL_COUNTS_ALLOCATIONS 0
#else
#define PETREL_COUNTS_ALLOCATIONS 1
#endif

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

#if PETREL_COUNTS_ALLOCATIONS
// The replacements below pair malloc with free on purpose; GCC cannot see
// that every delete of this binary comes here too.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  return operator new(size);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
#endif

namespace petrel::cortex {
namespace {

using testing_nets::BuildNet;

const std::string kRobot =
    std::string(PETREL_SOURCE_DIR) + "/cortex/test/data/hierarchy/robot.yaml";

class NoOpAction final : public PrimitiveAction {
 public:
  void Start(ActionContext& context) override { event_ = context.FindEvent("PassRequestSent"); }
  void Step(ActionContext& context) override {
    if (event_) context.RaiseEvent(*event_);
  }
  void Stop(ActionContext&) override {}

 private:
  std::optional<EventId> event_;
};

TEST(AllocationTest, NetExecutorTicksDoNotAllocate) {
  if (!PETREL_COUNTS_ALLOCATIONS) GTEST_SKIP() << "a sanitizer's allocator: nothing to count";
  NetExecutor dut(BuildNet(R"(
    marking: action.Search predicate.NOT_SeeBall
    T1: action.Search + predicate.SeeBall -> action.Move2Ball + predicate.SeeBall
    T2: action.Move2Ball + predicate.NOT_SeeBall -> action.Search + predicate.NOT_SeeBall
    event.Sent: action.Move2Ball -> action.Move2Ball + Sent
    T3: Sent -> Done
  )"));
  const PredicateId see = *dut.FindPredicate("SeeBall");
  const EventId sent = *dut.FindEvent("Sent");
  dut.Tick(1, Duration{0});
  const long before = g_allocations.load();
  int fired = 0;
  for (int i = 2; i < 10002; ++i) {
    dut.SetPredicate(see, i % 2 == 0);
    dut.RaiseEvent(sent);
    fired += dut.Tick(static_cast<std::uint64_t>(i), Duration{i}).fired;
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(fired, 10000);  // the loop did work
}

TEST(AllocationTest, HierarchyTicksDoNotAllocateEvenAcrossRoleChanges) {
  if (!PETREL_COUNTS_ALLOCATIONS) GTEST_SKIP() << "a sanitizer's allocator: nothing to count";
  const Hierarchy hierarchy =
      HierarchyLoader::LoadManifest(ReadHierarchyManifest(kRobot), nullptr, nullptr);
  std::vector<std::uint8_t> values(hierarchy.predicates().size(), 0);
  PredicateRegistry predicates;
  for (std::size_t i = 0; i < values.size(); ++i) {
    predicates.Register(hierarchy.predicates()[i], [&values, i] { return values[i] != 0; });
  }
  ActionRegistry actions;
  for (const std::string& name : hierarchy.actions()) actions.Register<NoOpAction>(name);
  HierarchyExecutor dut(hierarchy, predicates, actions);
  dut.Tick(Duration{0});
  // A pseudo-random walk over the predicates: roles, behaviours, macros and
  // actions start and stop all the time.
  std::uint32_t state = 12345;
  auto step = [&] {
    for (std::uint8_t& v : values) {
      state = state * 1664525u + 1013904223u;
      if ((state >> 28) < 5) v = static_cast<std::uint8_t>(1 - v);
    }
    dut.RaiseEvent("PassDoneSent");
  };
  for (int i = 1; i < 200; ++i) {  // visit the states once (nothing is created lazily, but be fair)
    step();
    dut.Tick(Duration{i});
  }
  const long before = g_allocations.load();
  for (int i = 200; i < 5200; ++i) {
    step();
    dut.Tick(Duration{i});
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_FALSE(dut.RunningNodes().empty());
}

}  // namespace
}  // namespace petrel::cortex
