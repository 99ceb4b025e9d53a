#pragma once
/// \file
/// The force-model interface: one const evaluation, no hidden state.

#include <sailforce/force_api_export.h>
#include <sailforce/diagnostics.hpp>
#include <sailforce/eval_context.hpp>

#include <Eigen/Core>

namespace sailforce {

/// A force model. Constructed once from its settings (throw ConfigError on bad settings), then
/// evaluated many times. Evaluations are const, have no call-order state and may run
/// concurrently on one instance: precompute everything at construction.
class SAILFORCE_FORCE_API ForceModel {
 public:
  ForceModel() = default;
  ForceModel(const ForceModel&) = delete;
  ForceModel& operator=(const ForceModel&) = delete;
  virtual ~ForceModel();  // defined in force_api: one vtable, one type_info

  /// Acceleration [m/s²] in GCRF. Same ctx, same result.
  virtual Eigen::Vector3d acceleration_gcrf_mps2(const EvalContext& ctx) const = 0;

  /// The EvalContext members this model reads (eval_context.hpp). Default: everything, so a
  /// model that does not say stays correct; declaring less makes every evaluation cheaper. Called
  /// once after construction; must not depend on anything but the settings.
  virtual EvalNeeds needs() const;

  /// Named intermediate quantities at ctx (called at output steps only). Default: none.
  virtual void diagnostics(const EvalContext& ctx, DiagnosticSink& out) const;
};

}  // namespace sailforce
