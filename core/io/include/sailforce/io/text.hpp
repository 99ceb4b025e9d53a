#pragma once
/// \file
/// The lines of the simple comma-separated tables sailforce reads (attitude tables, gravity-field
/// files): no quoting, and the blanks around a field are not part of it.

#include <string_view>
#include <vector>

namespace sailforce::io {

/// `s` without leading blanks and tabs, and without trailing blanks, tabs and '\r' (a CRLF file).
std::string_view trim_blanks(std::string_view s);

/// The fields of `line` between its commas, each trimmed; an empty line is one empty field.
std::vector<std::string_view> split_commas(std::string_view line);

}  // namespace sailforce::io
