// The public headers of petrel::cortex_analysis hold plain types only: Eigen is
// a private dependency, so this binary does not see Eigen's include directory
// and an Eigen include in any of these headers would not compile.

#include <gtest/gtest.h>

#include <type_traits>
#include <vector>

#include "petrel/cortex/analysis/absorption.h"
#include "petrel/cortex/analysis/ctmc.h"
#include "petrel/cortex/analysis/gspn_analysis.h"
#include "petrel/cortex/analysis/gspn_measure.h"
#include "petrel/cortex/analysis/gspn_simulation.h"
#include "petrel/cortex/analysis/gspn_state_space.h"
#include "petrel/cortex/analysis/net_composition.h"
#include "petrel/cortex/analysis/sensitivity.h"
#include "petrel/cortex/analysis/steady_state.h"
#include "petrel/cortex/analysis/transient.h"

namespace petrel::cortex {
namespace {

using Vector = std::vector<double>;

TEST(AnalysisPublicHeadersTest, VectorsAreStdVectors) {
  static_assert(std::is_same_v<decltype(Ctmc::exit_rates), Vector>);
  static_assert(std::is_same_v<decltype(Ctmc::initial), Vector>);
  static_assert(std::is_same_v<decltype(SteadyStateResult::probabilities), Vector>);
  static_assert(std::is_same_v<decltype(SteadyStateResult::sojourn), Vector>);
  static_assert(std::is_same_v<decltype(TransientPoint::distribution), Vector>);
  static_assert(std::is_same_v<decltype(&GspnStateSpace::TransitionRates),
                               Vector (GspnStateSpace::*)(TransitionId) const>);
  static_assert(
      std::is_same_v<decltype(&MeasureRewards), Vector (*)(const Measure&, const GspnStateSpace&)>);
  const Ctmc empty;
  EXPECT_EQ(empty.num_states(), 0);
  EXPECT_EQ(empty.rates.size(), 0);
  EXPECT_EQ(empty.num_edges(), 0);
}

}  // namespace
}  // namespace petrel::cortex
