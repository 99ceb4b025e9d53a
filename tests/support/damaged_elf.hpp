#pragma once
// Damaged copies of a good plugin file, for the loader tests (tests/loader/test_damaged_plugins.cpp)
// and the end-to-end ones (tests/app/test_sailprop_cli.cpp). The layout of the good file is read
// here with <elf.h> directly, not with core/host/src/elf_check.cpp, so that a test's expected
// offsets and indices do not come from the code under test.
#include <elf.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sailforce::test {

inline std::string read_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_bytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

/// Where the headers of a well-formed 64-bit ELF file are, and the section names.
struct ElfLayout {
  Elf64_Ehdr eh{};
  std::vector<Elf64_Phdr> ph;
  std::vector<Elf64_Shdr> sh;
  std::vector<std::string> names;

  /// Index of the section called `name`, or -1.
  int section(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return static_cast<int>(i);
    return -1;
  }
  /// File offset of field `field_offset` within program header `i` / section header `i`.
  std::uint64_t ph_field(std::size_t i, std::size_t field_offset) const {
    return eh.e_phoff + i * sizeof(Elf64_Phdr) + field_offset;
  }
  std::uint64_t sh_field(std::size_t i, std::size_t field_offset) const {
    return eh.e_shoff + i * sizeof(Elf64_Shdr) + field_offset;
  }
};

template <class T>
T peek(const std::string& bytes, std::uint64_t offset) {
  if (offset + sizeof(T) > bytes.size()) throw std::runtime_error("peek beyond the test file");
  T v;
  std::memcpy(&v, bytes.data() + offset, sizeof(T));
  return v;
}

template <class T>
void poke(std::string& bytes, std::uint64_t offset, T value) {
  if (offset + sizeof(T) > bytes.size()) throw std::runtime_error("poke beyond the test file");
  std::memcpy(bytes.data() + offset, &value, sizeof(T));
}

/// The layout of a good file (throws on anything unexpected: the tests need a sound original).
inline ElfLayout parse_elf(const std::string& bytes) {
  ElfLayout l;
  l.eh = peek<Elf64_Ehdr>(bytes, 0);
  if (std::memcmp(l.eh.e_ident, ELFMAG, SELFMAG) != 0 || l.eh.e_ident[EI_CLASS] != ELFCLASS64)
    throw std::runtime_error("the test's original is not a 64-bit ELF file");
  for (std::size_t i = 0; i < l.eh.e_phnum; ++i)
    l.ph.push_back(peek<Elf64_Phdr>(bytes, l.eh.e_phoff + i * sizeof(Elf64_Phdr)));
  for (std::size_t i = 0; i < l.eh.e_shnum; ++i)
    l.sh.push_back(peek<Elf64_Shdr>(bytes, l.eh.e_shoff + i * sizeof(Elf64_Shdr)));
  const Elf64_Shdr& names = l.sh.at(l.eh.e_shstrndx);
  for (const auto& s : l.sh) l.names.emplace_back(bytes.c_str() + names.sh_offset + s.sh_name);
  return l;
}

}  // namespace sailforce::test
