// dependent.csv: the dependent variables (host/dependent.hpp), one row per sampled instant.
#include <sailforce/host/outputs.hpp>

#include <fmt/format.h>

namespace sailforce::host {
namespace {

class DependentWriter final : public RunWriter {
 public:
  std::string_view file_name() const override { return "dependent.csv"; }
  void begin(const RunInfo& info) override { info_ = info; }
  void dependent(double t_s, const std::vector<double>& values) override {
    fmt::memory_buffer row;
    fmt::format_to(fmt::appender(row), "{},{:.3f}", info_.epoch_at(t_s), t_s);
    for (const double v : values) fmt::format_to(fmt::appender(row), ",{:.12e}", v);
    row.push_back('\n');
    rows_.append(row.data(), row.size());
  }
  // The column names come with the result: the models are composed into the run's Dynamics
  // after begin() (which runs before the output folder is prepared).
  std::string end(const RunResult& r) override {
    std::string csv = "epoch_utc,t_s";
    for (const std::string& c : r.dependent.columns) csv += "," + c;
    csv += '\n';
    return csv + rows_;
  }

 private:
  RunInfo info_;
  std::string rows_;
};

}  // namespace

std::unique_ptr<RunWriter> make_dependent_writer() { return std::make_unique<DependentWriter>(); }

}  // namespace sailforce::host
