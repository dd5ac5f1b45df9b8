// What the team bus itself adds per message on top of DDS: converting the plain
// C++ type to the generated wire type (on write) and back (on receive).
#include <benchmark/benchmark.h>

#include "conversions.h"
#include "petrel/testing/sample_messages.h"

namespace petrel::comms::internal {
namespace {

template <typename T>
void BM_ToWire(benchmark::State& state) {
  const T plain = petrel::testing::Sample<T>(1);
  typename WireType<T>::Type wire;
  for (auto _ : state) {
    ToIdl(plain, &wire);
    benchmark::DoNotOptimize(wire);
  }
}

template <typename T>
void BM_FromWire(benchmark::State& state) {
  typename WireType<T>::Type wire;
  ToIdl(petrel::testing::Sample<T>(1), &wire);
  T plain;                     // reused, as the reader's listener sample is
  const ReceiveLimits limits;  // the checks a reader makes on arrival, cost included
  for (auto _ : state) {
    auto flaw = FromIdl(wire, limits, &plain);
    benchmark::DoNotOptimize(flaw);
    benchmark::DoNotOptimize(plain);
  }
}

BENCHMARK_TEMPLATE(BM_ToWire, wisdom::WorldInfo);
BENCHMARK_TEMPLATE(BM_FromWire, wisdom::WorldInfo);
BENCHMARK_TEMPLATE(BM_ToWire, wisdom::CommitmentMessage);
BENCHMARK_TEMPLATE(BM_FromWire, wisdom::CommitmentMessage);
BENCHMARK_TEMPLATE(BM_ToWire, wisdom::CameraFrame);
BENCHMARK_TEMPLATE(BM_FromWire, wisdom::CameraFrame);

}  // namespace
}  // namespace petrel::comms::internal

BENCHMARK_MAIN();
