#pragma once
// Shared by the sweep sources (sweep_spec.cpp, sweep_cases.cpp, sweep_log.cpp, sweep_run.cpp and
// the reports); not installed.
#include <sailforce/host/sweep.hpp>

namespace sailforce::host::detail {

/// The scenario tree of one case: the base scenario with the case's epoch, LTAN, law and model,
/// the propagation overrides, and no trajectory outputs.
ConfigNode case_tree(const SweepSpec& spec, const SweepCase& c);

/// `what` prefixed with the sweep file and the case, for errors of one case.
std::string case_context(const SweepSpec& spec, const SweepCase& c, const std::string& what);

}  // namespace sailforce::host::detail
