// Key functions of the types that cross the plugin boundary live here, in libsailforce_force_api,
// so their vtables and type_info exist once (exceptions from plugins are caught by type).
#include <sailforce/attitude_law.hpp>
#include <sailforce/config.hpp>
#include <sailforce/diagnostics.hpp>
#include <sailforce/force_model.hpp>

namespace sailforce {

ForceModel::~ForceModel() = default;
EvalNeeds ForceModel::needs() const { return EvalNeeds::kAll; }
void ForceModel::diagnostics(const EvalContext&, DiagnosticSink&) const {}
AttitudeLaw::~AttitudeLaw() = default;
int AttitudeLaw::switch_count() const { return 0; }
double AttitudeLaw::switching_function(const AttitudeInput&, int) const { return 1.0; }
Eigen::Vector3d AttitudeLaw::normal_gcrf(const AttitudeInput& in) const { return rot_gcrf_from_body(in).col(2); }
DiagnosticSink::~DiagnosticSink() = default;
ConfigError::~ConfigError() = default;

}  // namespace sailforce
