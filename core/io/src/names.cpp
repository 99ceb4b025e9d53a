#include <sailforce/io/names.hpp>

#include <string>

namespace sailforce::io {

namespace {
bool is_control(unsigned char c) { return c < 0x20 || c == 0x7f; }
std::string byte_hex(unsigned char c) {
  static const char* d = "0123456789abcdef";
  return std::string("0x") + d[c >> 4] + d[c & 15];
}
}  // namespace

std::optional<std::string> file_component_problem(std::string_view name) {
  if (name.empty()) return "it is empty";
  // std::string(…).append: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string&&.
  if (name.size() > 200) return std::string("it is longer than 200 bytes (").append(std::to_string(name.size())) + ")";
  if (name == "." || name == "..") return std::string("\"").append(name) + "\" names a folder, not a new file";
  for (unsigned char c : name) {
    if (c == '/' || c == '\\') return "it contains a path separator ('" + std::string(1, char(c)) + "')";
    if (is_control(c)) return "it contains a control character (" + byte_hex(c) + ")";
  }
  return std::nullopt;
}

std::optional<std::string> single_line_problem(std::string_view text, std::size_t max_bytes) {
  if (text.size() > max_bytes)
    return "it is longer than " + std::to_string(max_bytes) + " bytes (" + std::to_string(text.size()) + ")";
  for (unsigned char c : text)
    if (is_control(c)) return "it contains a control character (" + byte_hex(c) + ")";
  return std::nullopt;
}

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string gnuplot_string(std::string_view text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'')
      out += "''";
    else if (is_control(static_cast<unsigned char>(c)))
      out += ' ';
    else
      out += c;
  }
  return out + "'";
}

std::string clip_for_message(std::string_view text, std::size_t max_bytes) {
  if (text.size() <= max_bytes) return std::string(text);
  std::size_t cut = max_bytes;
  // Back up over UTF-8 continuation bytes so the cut never splits a character.
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return std::string(text.substr(0, cut)) + "... (" + std::to_string(text.size()) + " bytes)";
}

}  // namespace sailforce::io
