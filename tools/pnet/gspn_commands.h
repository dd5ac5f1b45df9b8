#pragma once
// The GSPN analysis subcommands of pnet: `pnet solve`, `pnet sensitivity` and
// `pnet simulate`
// (docs/gspn.md). Each Add* registers a CLI11 subcommand whose callback runs
// it; a failure ends pnet with a non-zero exit code (via CLI::RuntimeError).

#include <CLI/CLI.hpp>

namespace petrel::pnet {

/// `pnet solve FILE... [--steady] [--transient T1,T2,...] [--absorption]
/// [--measure NAME=EXPR]... [--set TRANSITION.rate=VALUE]... [--json]`
CLI::App* AddSolveCommand(CLI::App* pnet);

/// `pnet sensitivity FILE... --measure NAME=EXPR (--transient T | --steady |
/// --absorption) [--factor F] [--group NAME=T1,T2,...]... [--json]`
CLI::App* AddSensitivityCommand(CLI::App* pnet);

/// `pnet simulate FILE... --until T --measure NAME=EXPR... [--runs N] [--seed S]
/// [--transient T1,T2,...] [--steady] [--confidence C] [--warmup W] [--batches B]
/// [--threads J] [--json]`
CLI::App* AddSimulateCommand(CLI::App* pnet);

}  // namespace petrel::pnet
