# cortex/analysis: the GSPN/CTMC analysis of cortex's nets (docs/gspn.md).
# Composed action models, the tangible state space as a CTMC, steady-state,
# transient and absorption solutions, measures and sensitivity; what
# `pnet solve` and `pnet sensitivity` run. Built on petrel::cortex. The
# solvers use Eigen, privately: the public headers hold plain vectors only
# (ctmc.h's RateMatrix is a compressed-sparse-column matrix of std::vectors).
petrel_add_library(cortex_analysis
  SOURCES
    src/absorption.cpp
    src/ctmc.cpp
    src/ctmc_solvers.cpp
    src/gspn_analysis.cpp
    src/gspn_compiled_net.cpp
    src/gspn_measure.cpp
    src/gspn_simulation.cpp
    src/gspn_state_space.cpp
    src/gspn_vanishing.cpp
    src/net_composition.cpp
    src/sensitivity.cpp
    src/steady_state.cpp
    src/transient.cpp
  PUBLIC_DEPS petrel::cortex
  PRIVATE_DEPS Eigen3::Eigen Threads::Threads)

if(PETREL_BUILD_TESTS)
  # public_headers: the headers compile without Eigen's include directory.
  foreach(unit IN ITEMS gspn_state_space steady_state transient absorption net_composition
                        gspn_measure gspn_analysis gspn_simulation analysis_models public_headers)
    petrel_add_test(cortex_analysis_${unit}_test SOURCES test/${unit}_test.cpp
                    DEPS petrel::cortex_analysis LABELS unit)
  endforeach()
endif()
