#pragma once
// Helpers of the sweep tests (tests/sweep/*.cpp): a fresh scratch directory, running sailprop
// without a shell (an argument vector, so hostile names reach it unchanged), and reading the
// CSV files a sweep writes (RFC 4180: quoted fields may hold commas, quotes and newlines).
#include <sailforce/io/process.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace sailforce::test {

namespace fs = std::filesystem;

inline fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sailforce_test_sweep_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Runs argv (argv[0] a path or a name on $PATH) in `cwd` (empty: this one), standard output and
/// error to `log` (truncated first); returns the exit status (128 + N when killed by signal N).
inline int run(const std::vector<std::string>& argv, const fs::path& log, const fs::path& cwd = {}) {
  std::error_code ec;
  fs::remove(log, ec);
  return sailforce::io::run_program(argv, cwd, log);
}

inline std::string read_text(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::size_t count_lines(const fs::path& f) {
  std::ifstream in(f);
  std::size_t n = 0;
  std::string line;
  while (std::getline(in, line)) n += line.empty() ? 0 : 1;
  return n;
}

/// Records of a CSV text (RFC 4180).
inline std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false, any = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
      any = true;
    } else if (c == ',') {
      row.push_back(field);
      field.clear();
      any = true;
    } else if (c == '\n') {
      row.push_back(field);
      rows.push_back(row);
      row.clear();
      field.clear();
      any = false;
    } else if (c != '\r') {
      field += c;
      any = true;
    }
  }
  if (any || !field.empty()) {
    row.push_back(field);
    rows.push_back(row);
  }
  return rows;
}

/// The rows of a CSV file as header → value maps. A row with another number of fields than the
/// header gets the key "__fields" holding its count, so tests can insist on well-formed rows.
inline std::vector<std::map<std::string, std::string>> read_csv(const fs::path& f) {
  const auto records = parse_csv(read_text(f));
  std::vector<std::map<std::string, std::string>> rows;
  if (records.empty()) return rows;
  const auto& head = records.front();
  for (std::size_t r = 1; r < records.size(); ++r) {
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < records[r].size() && i < head.size(); ++i) row[head[i]] = records[r][i];
    if (records[r].size() != head.size()) row["__fields"] = std::to_string(records[r].size());
    rows.push_back(row);
  }
  return rows;
}

}  // namespace sailforce::test
