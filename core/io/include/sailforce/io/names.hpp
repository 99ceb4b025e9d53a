#pragma once
/// \file
/// Checks and quoting for strings that come from user input and end up in file
/// names or in the fields of text formats (CSV, CCSDS OEM, gnuplot scripts).

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace sailforce::io {

/// Why `name` cannot be used as one path component (a file or folder name made
/// from a scenario or sweep name), or nullopt if it can: it must be non-empty,
/// at most 200 bytes, not "." or
/// "..", and contain no '/', '\\', control character (bytes < 0x20 and 0x7f) or
/// NUL.
std::optional<std::string> file_component_problem(std::string_view name);

/// Why `text` cannot go into a one-line text field (OEM header values, log
/// labels), or nullopt: no control characters (newline, carriage return, tab,
/// ...), at most max_bytes.
std::optional<std::string> single_line_problem(std::string_view text, std::size_t max_bytes = 200);

/// One CSV field (RFC 4180): returned as is when it has no comma, quote, CR or
/// LF; otherwise quoted with inner quotes doubled.
std::string csv_field(std::string_view text);

/// A string literal for a gnuplot script: single-quoted, in which gnuplot
/// interprets nothing but '' (a quote). Control characters are replaced by
/// spaces, so the literal stays on one line.
std::string gnuplot_string(std::string_view text);

/// `text` cut to at most max_bytes for an error message, with "... (N bytes)"
/// appended when cut (never splits a UTF-8 sequence).
std::string clip_for_message(std::string_view text, std::size_t max_bytes = 200);

}  // namespace sailforce::io
