// trajectory.oem: a CCSDS OEM 2.0 (502.0-B-2) ephemeris, GCRF, UTC, km and km/s.
#include <sailforce/host/outputs.hpp>

#include <sailforce/io/names.hpp>
#include "number_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace sailforce::host {
namespace {

// INTERPOLATION_DEGREE: Hermite on position and velocity at n consecutive samples has degree
// 2n − 1; three samples (degree 5) is what the file recommends, fewer when it has fewer.
int oem_hermite_degree(std::size_t samples) {
  return static_cast<int>(std::clamp<std::size_t>(2 * std::max<std::size_t>(samples, 1) - 1, 1, 5));
}

// Loaded scenarios have a checked object name (scenario.cpp); one built in code may not, and a
// value that would break the header (empty, several lines) is refused rather than written.
void check_header(const RunInfo& info) {
  if (const auto problem = io::single_line_problem(info.object_id))
    throw std::invalid_argument("OEM OBJECT_ID \"" + io::clip_for_message(info.object_id) + "\": " + *problem);
  if (info.object_name.empty())
    throw std::invalid_argument("OEM OBJECT_NAME: the spacecraft and the scenario have no name");
  if (const auto problem = io::single_line_problem(info.object_name))
    throw std::invalid_argument("OEM OBJECT_NAME \"" + io::clip_for_message(info.object_name) + "\": " + *problem);
  if (const auto problem = io::single_line_problem(info.scenario))
    throw std::invalid_argument("OEM COMMENT: scenario name \"" + io::clip_for_message(info.scenario) +
                                "\": " + *problem);
}

// The header: the file's first lines, up to the comment before the data lines.
std::string oem_header(const RunInfo& info, const std::string& stop_epoch, std::size_t samples) {
  std::string oem;
  oem += "CCSDS_OEM_VERS = 2.0\n";
  oem += "CREATION_DATE = " + info.created_utc + "\n";
  oem += "ORIGINATOR = sailforce\n\n";
  oem += "META_START\n";
  oem += "OBJECT_NAME = " + info.object_name + "\n";
  oem += "OBJECT_ID = " + info.object_id + "\n";
  oem += "CENTER_NAME = EARTH\n";
  oem += "REF_FRAME = GCRF\n";
  oem += "TIME_SYSTEM = UTC\n";
  oem += "START_TIME = " + info.epoch_at(0.0) + "\n";
  oem += "STOP_TIME = " + stop_epoch + "\n";
  oem += "INTERPOLATION = HERMITE\n";
  oem += "INTERPOLATION_DEGREE = " + std::to_string(oem_hermite_degree(samples)) + "\n";
  oem += "META_STOP\n\n";
  oem += "COMMENT position km, velocity km/s; propagated by sailprop (scenario " + info.scenario + ")\n";
  return oem;
}

class OemWriter final : public RunWriter {
 public:
  std::string_view file_name() const override { return "trajectory.oem"; }
  void begin(const RunInfo& info) override {
    check_header(info);
    info_ = info;
    // The rows follow the header as they come; two fields of the header are known only at the
    // end (STOP_TIME, the interpolation degree), so it goes out now with stand-ins of their
    // widths (an epoch's text has one width within the time scales, the degree one digit) and
    // is replaced by patches() at the end.
    pending_ = oem_header(info_, info_.epoch_at(0.0), 3);
    header_bytes_ = pending_.size();
  }
  void sample(const RunSample& s) override {
    const State& x = s.x;
    // "{} {:.9f} {:.9f} {:.9f} {:.12f} {:.12f} {:.12f}" (number_text.hpp), zeros without a sign.
    pending_ += info_.epoch_at(s.t_s);
    pending_ += ' ';
    // The six numbers trajectory.csv prints for this sample (formatted once), space-separated.
    const std::size_t at = pending_.size();
    pending_ += detail::state_km_text(x);
    std::replace(pending_.begin() + static_cast<std::ptrdiff_t>(at), pending_.end(), ',', ' ');
    pending_ += '\n';
    ++samples_;
    last_t_s_ = s.t_s;
  }
  std::string end(const RunResult& r) override {
    // STOP_TIME is the last data line's epoch: a run stopped between output instants
    // (interrupted, max_steps, an error) ends after its last sample.
    std::string header = oem_header(info_, info_.epoch_at(samples_ > 0 ? last_t_s_ : r.t_end_s), samples_);
    if (header.size() != header_bytes_)  // not reached: the epochs of the time scales' years
      throw std::logic_error("trajectory.oem: the header's final text (" + std::to_string(header.size()) +
                             " bytes) is not as long as the one written first (" + std::to_string(header_bytes_) + ")");
    patches_ = {TextPatch{0, std::move(header)}};
    return std::move(pending_);
  }
  std::vector<TextPatch> patches() const override { return patches_; }

 private:
  RunInfo info_;
  std::size_t header_bytes_ = 0, samples_ = 0;
  double last_t_s_ = 0.0;
  std::vector<TextPatch> patches_;
};

}  // namespace

std::unique_ptr<RunWriter> make_oem_writer() { return std::make_unique<OemWriter>(); }

}  // namespace sailforce::host
