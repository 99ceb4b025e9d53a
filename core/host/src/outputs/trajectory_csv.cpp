// trajectory.csv: the GCRF state and osculating elements of every output sample.
#include <sailforce/host/outputs.hpp>

#include <fmt/format.h>

namespace sailforce::host {
namespace {

class TrajectoryCsvWriter final : public RunWriter {
 public:
  std::string_view file_name() const override { return "trajectory.csv"; }
  void begin(const RunInfo& info) override {
    info_ = info;
    csv_.reserve(1 << 20);
    csv_ +=
        "epoch_utc,t_s,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s,a_km,e,i_deg,raan_deg,argp_deg,ta_deg,radial_altitude_"
        "km\n";
  }
  void sample(const RunSample& s) override {
    const State& x = s.x;
    const StateReport r = report_state(x);
    // Format into one reused buffer (no temporary string, no per-character appends to the
    // string through an iterator), then append the row.
    row_.clear();
    fmt::format_to(
        fmt::appender(row_),
        "{},{:.3f},{:.9f},{:.9f},{:.9f},{:.12f},{:.12f},{:.12f},{:.9f},{:.10e},{:.9f},{:.9f},{:.9f},{:.9f},{:.9f}\n",
        info_.epoch_at(s.t_s), s.t_s, x[0] / 1e3, x[1] / 1e3, x[2] / 1e3, x[3] / 1e3, x[4] / 1e3, x[5] / 1e3, r.a_km,
        r.e, r.i_deg, r.raan_deg, r.argp_deg, r.ta_deg, r.radial_altitude_km);
    append_without_negative_zeros(csv_, std::string_view(row_.data(), row_.size()));
  }
  std::string end(const RunResult&) override { return std::move(csv_); }

 private:
  RunInfo info_;
  std::string csv_;
  fmt::memory_buffer row_;
};

}  // namespace

std::unique_ptr<RunWriter> make_trajectory_csv_writer() { return std::make_unique<TrajectoryCsvWriter>(); }

}  // namespace sailforce::host
