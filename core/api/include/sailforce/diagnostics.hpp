#pragma once
/// \file
/// Where models report named intermediate quantities (`sailprop eval --json`).

#include <sailforce/force_api_export.h>

#include <Eigen/Core>

#include <string_view>

namespace sailforce {

/// Receives diagnostics. Keys are snake_case and carry their unit (`flux_albedo_wpm2`,
/// `pca_rad`); dimensionless ones carry none (`g_fns_in`).
class SAILFORCE_FORCE_API DiagnosticSink {
 public:
  DiagnosticSink() = default;
  DiagnosticSink(const DiagnosticSink&) = delete;
  DiagnosticSink& operator=(const DiagnosticSink&) = delete;
  virtual ~DiagnosticSink();
  virtual void scalar(std::string_view key, double value) = 0;
  virtual void vector(std::string_view key, const Eigen::Vector3d& value) = 0;
  virtual void text(std::string_view key, std::string_view value) = 0;
};

}  // namespace sailforce
