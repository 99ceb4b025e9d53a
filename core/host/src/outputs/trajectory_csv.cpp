// trajectory.csv: the GCRF state and osculating elements of every output sample.
#include <sailforce/host/outputs.hpp>

#include "number_text.hpp"

namespace sailforce::host {
namespace {

class TrajectoryCsvWriter final : public RunWriter {
 public:
  std::string_view file_name() const override { return "trajectory.csv"; }
  void begin(const RunInfo& info) override {
    info_ = info;
    pending_ +=
        "epoch_utc,t_s,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s,a_km,e,i_deg,raan_deg,argp_deg,ta_deg,radial_altitude_"
        "km\n";
  }
  void sample(const RunSample& s) override {
    const State& x = s.x;
    const StateReport r = report_state(x);
    // Numbers appended in place (number_text.hpp): the digits of "{:.9f}" etc. without a format
    // string parsed per row, and without the sign of a number printed as zero.
    std::string& csv = pending_;
    const auto field = [&](double v, int decimals) {
      csv += ',';
      detail::append_fixed_unsigned_zero(csv, v, decimals);
    };
    csv += info_.epoch_at(s.t_s);
    field(s.t_s, 3);
    csv += ',';
    csv += detail::state_km_text(x);  // shared with trajectory.oem's row
    field(r.a_km, 9);
    csv += ',';
    detail::append_scientific_unsigned_zero(csv, r.e, 10);
    for (const double v : {r.i_deg, r.raan_deg, r.argp_deg, r.ta_deg, r.radial_altitude_km}) field(v, 9);
    csv += '\n';
  }
  std::string end(const RunResult&) override { return std::move(pending_); }

 private:
  RunInfo info_;
};

}  // namespace

std::unique_ptr<RunWriter> make_trajectory_csv_writer() { return std::make_unique<TrajectoryCsvWriter>(); }

}  // namespace sailforce::host
