// dependent.csv: the dependent variables (host/dependent.hpp), one row per sampled instant.
#include <sailforce/host/outputs.hpp>

#include <fmt/format.h>

#include <iterator>

namespace sailforce::host {
namespace {

class DependentWriter final : public RunWriter {
 public:
  std::string_view file_name() const override { return "dependent.csv"; }
  void begin(const RunInfo& info) override { info_ = info; }
  // The header once the columns are known (the models are composed into the run's Dynamics
  // after begin(), which runs before the output folder is prepared), then the rows as they come.
  void dependent_columns(const std::vector<std::string>& columns) override {
    pending_ = "epoch_utc,t_s";
    for (const std::string& c : columns) pending_ += "," + c;
    pending_ += '\n';
  }
  void dependent(double t_s, const std::vector<double>& values) override {
    fmt::format_to(std::back_inserter(pending_), "{},{:.3f}", info_.epoch_at(t_s), t_s);
    for (const double v : values) fmt::format_to(std::back_inserter(pending_), ",{:.12e}", v);
    pending_ += '\n';
  }
  std::string end(const RunResult&) override { return std::move(pending_); }

 private:
  RunInfo info_;
};

}  // namespace

std::unique_ptr<RunWriter> make_dependent_writer() { return std::make_unique<DependentWriter>(); }

}  // namespace sailforce::host
