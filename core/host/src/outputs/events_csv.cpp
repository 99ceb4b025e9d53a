// events.csv: the eclipse entries and exits of the run, in time order.
#include <sailforce/host/outputs.hpp>

#include <fmt/format.h>

namespace sailforce::host {
namespace {

class EventsWriter final : public RunWriter {
 public:
  std::string_view file_name() const override { return "events.csv"; }
  void begin(const RunInfo& info) override {
    info_ = info;
    pending_ = "epoch_utc,t_s,event\n";
  }
  void event(const radiation::EclipseEvent& e) override {
    pending_ += fmt::format("{},{:.3f},{}\n", info_.epoch_at(e.t_s), e.t_s, radiation::to_string(e.kind));
  }
  std::string end(const RunResult&) override { return std::move(pending_); }

 private:
  RunInfo info_;
};

}  // namespace

std::unique_ptr<RunWriter> make_events_writer() { return std::make_unique<EventsWriter>(); }

}  // namespace sailforce::host
