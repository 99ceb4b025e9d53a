#pragma once
/// \file
/// The files of a run, each made by a writer over the typed RunResult (host/run_result.hpp).
/// run_scenario feeds the writers as the run goes (begin, then samples, dependent rows and
/// eclipse events, each kind in time order, then end). A writer appends the text it can make at
/// once to pending(), which run_scenario moves into the file's exclusive temporary in pieces as
/// the run goes (io::AtomicFile: a long run's text is never whole in memory); what end() returns
/// follows, the patches() replace what only the end knows (same lengths), and a rename puts the
/// file in place. Writers do no I/O themselves, so a RunResult built by hand (replay()) gives
/// the same bytes as the run that made it.

#include <sailforce/host/run_result.hpp>
#include <sailforce/host/scenario.hpp>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace sailforce::host {

/// Bytes of a file to replace after the fact: [offset, offset + bytes.size()).
struct TextPatch {
  std::size_t offset = 0;
  std::string bytes;
};

class RunWriter {
 public:
  virtual ~RunWriter() = default;
  /// The file this writer makes in the output folder, e.g. "trajectory.csv".
  virtual std::string_view file_name() const = 0;
  /// Before the propagation: a writer that cannot write what `info` holds (an OEM header field
  /// over several lines, ...) throws here, before the output folder is touched.
  virtual void begin(const RunInfo& info) { (void)info; }
  virtual void sample(const RunSample& s) { (void)s; }
  /// The dependent variables' column names (RunResult::dependent.columns), before their rows.
  virtual void dependent_columns(const std::vector<std::string>& columns) { (void)columns; }
  virtual void dependent(double t_s, const std::vector<double>& row) { (void)t_s, (void)row; }
  virtual void event(const radiation::EclipseEvent& e) { (void)e; }
  /// After the propagation: the rest of the file's text, everything not yet taken from
  /// pending() (a writer that makes its text only here returns all of it).
  virtual std::string end(const RunResult& r) = 0;
  /// After end(): replacements, each of the length it replaces, of bytes handed out before the
  /// end knew them (the OEM header's STOP_TIME). Offsets from the start of the file.
  virtual std::vector<TextPatch> patches() const { return {}; }

  /// The text made so far and not yet written: the host takes it while the run goes on, and
  /// empties it keeping its capacity (so the buffer's memory is touched once).
  std::string& pending() { return pending_; }

 protected:
  std::string pending_;
};

std::unique_ptr<RunWriter> make_trajectory_csv_writer();  ///< trajectory.csv
std::unique_ptr<RunWriter> make_oem_writer();             ///< trajectory.oem (CCSDS OEM 2.0)
std::unique_ptr<RunWriter> make_events_writer();          ///< events.csv
std::unique_ptr<RunWriter> make_dependent_writer();       ///< dependent.csv
std::unique_ptr<RunWriter> make_summary_writer();         ///< summary.json

/// The writers of the files `output` selects ([output] formats), in the order they are written:
/// events, trajectory CSV, OEM, dependent, and summary.json always, last.
std::vector<std::unique_ptr<RunWriter>> make_writers(const Scenario::Output& output);

/// Feeds a finished result to `w` (begin, every sample, dependent row and event, end) and returns
/// the file text, its patches applied.
std::string replay(const RunResult& r, RunWriter& w);

}  // namespace sailforce::host
