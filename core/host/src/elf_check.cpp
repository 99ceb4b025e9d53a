// The plugin file check: a 64-bit ELF shared object read through bounded reads on one open
// descriptor, every header, segment, dynamic entry and section table checked against the file's
// size before anything is read from where it points, then the exported names listed.
// One file on purpose (about 400 lines): the checks follow the order in which the dynamic loader
// reads the image and share the bounds helpers at the top; split, a reader could no longer see
// in one place that every offset is checked before it is used.
#include <sailforce/host/elf_check.hpp>

#include <sailforce/io/files.hpp>

#include <elf.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <optional>

namespace sailforce::host {
namespace {

static_assert(sizeof(void*) == 8, "the plugin file check knows 64-bit ELF only");

constexpr unsigned char kHostData = std::endian::native == std::endian::little ? ELFDATA2LSB : ELFDATA2MSB;
#if defined(__x86_64__)
constexpr std::uint16_t kHostMachine = EM_X86_64;
#elif defined(__aarch64__)
constexpr std::uint16_t kHostMachine = EM_AARCH64;
#elif defined(__powerpc64__)
constexpr std::uint16_t kHostMachine = EM_PPC64;
#elif defined(__riscv)
constexpr std::uint16_t kHostMachine = EM_RISCV;
#elif defined(__s390x__)
constexpr std::uint16_t kHostMachine = EM_S390;
#else
constexpr std::uint16_t kHostMachine = EM_NONE;  // unknown host: the machine is left to dlopen
#endif

// A shared object has a dozen program headers and a few dozen sections; these bounds only keep a
// junk header from making us read megabytes of tables.
constexpr std::uint16_t kMaxSegments = 1024;
constexpr std::uint64_t kMaxDynamicBytes = 1 << 20;

/// Closes the descriptor on every return path.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

std::string str(std::uint64_t v) { return std::to_string(v); }

/// Reads exactly `n` bytes at `offset`; the caller has checked that they lie inside the file.
bool read_at(int fd, void* buf, std::size_t n, std::uint64_t offset) {
  auto* p = static_cast<char*>(buf);
  while (n > 0) {
    const ssize_t got = ::pread(fd, p, n, static_cast<off_t>(offset));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    p += got;
    n -= static_cast<std::size_t>(got);
    offset += static_cast<std::uint64_t>(got);
  }
  return true;
}

/// End of [offset, offset + length) when it lies within `size` bytes, without overflow.
std::optional<std::uint64_t> end_within(std::uint64_t offset, std::uint64_t length, std::uint64_t size) {
  if (offset > size || length > size - offset) return std::nullopt;
  return offset + length;
}

/// "ends at byte N" for a range whose end may not fit in 64 bits.
std::string end_text(std::uint64_t offset, std::uint64_t length) {
  if (length > UINT64_MAX - offset) return "ends past byte 2^64";
  return "ends at byte " + str(offset + length);
}

const char* type_name(std::uint16_t type) {
  switch (type) {
    case ET_NONE:
      return "ET_NONE";
    case ET_REL:
      return "ET_REL (an object file)";
    case ET_EXEC:
      return "ET_EXEC (an executable)";
    case ET_CORE:
      return "ET_CORE (a core dump)";
    default:
      return "unknown";
  }
}

const char* segment_name(std::uint32_t type) {
  switch (type) {
    case PT_LOAD:
      return "PT_LOAD";
    case PT_DYNAMIC:
      return "PT_DYNAMIC";
    case PT_INTERP:
      return "PT_INTERP";
    case PT_NOTE:
      return "PT_NOTE";
    case PT_PHDR:
      return "PT_PHDR";
    case PT_TLS:
      return "PT_TLS";
    case PT_GNU_EH_FRAME:
      return "PT_GNU_EH_FRAME";
    case PT_GNU_RELRO:
      return "PT_GNU_RELRO";
    case PT_GNU_PROPERTY:
      return "PT_GNU_PROPERTY";
    default:
      return nullptr;
  }
}

std::string segment_label(std::size_t i, const Elf64_Phdr& ph) {
  const char* name = segment_name(ph.p_type);
  return "segment " + str(i) + " (" + (name ? std::string(name) : "type " + str(ph.p_type)) + ")";
}

std::string check_header(const Elf64_Ehdr& h, std::uint64_t size) {
  if (h.e_ident[EI_CLASS] != ELFCLASS64)
    return "ELF class " + str(h.e_ident[EI_CLASS]) + (h.e_ident[EI_CLASS] == ELFCLASS32 ? " (32-bit)" : "") +
           ", this host loads ELFCLASS64 (2) only";
  if (h.e_ident[EI_DATA] != kHostData)
    return "ELF data encoding " + str(h.e_ident[EI_DATA]) + ", this host needs " + str(kHostData) +
           (kHostData == ELFDATA2LSB ? " (little-endian)" : " (big-endian)");
  if (h.e_ident[EI_VERSION] != EV_CURRENT || h.e_version != EV_CURRENT)
    return "ELF version " + str(h.e_ident[EI_VERSION]) + "/" + str(h.e_version) + ", expected 1";
  if (h.e_type != ET_DYN)
    return "ELF type " + str(h.e_type) + " " + type_name(h.e_type) + ", a plugin must be ET_DYN (3, a shared object)";
  if (kHostMachine != EM_NONE && h.e_machine != kHostMachine)
    return "ELF machine " + str(h.e_machine) + ", this host is machine " + str(kHostMachine);
  if (h.e_ehsize != sizeof(Elf64_Ehdr))
    return "ELF header size e_ehsize = " + str(h.e_ehsize) + ", expected " + str(sizeof(Elf64_Ehdr));
  if (h.e_phentsize != sizeof(Elf64_Phdr))
    return "program header size e_phentsize = " + str(h.e_phentsize) + ", expected " + str(sizeof(Elf64_Phdr));
  if (h.e_phnum == 0 || h.e_phnum > kMaxSegments)
    return "e_phnum = " + str(h.e_phnum) + " program headers, expected 1 to " + str(kMaxSegments);
  const std::uint64_t ph_bytes = std::uint64_t{h.e_phnum} * sizeof(Elf64_Phdr);
  if (!end_within(h.e_phoff, ph_bytes, size))
    return "truncated ELF: program header table (e_phoff = " + str(h.e_phoff) + ", " + str(h.e_phnum) + " entries) " +
           end_text(h.e_phoff, ph_bytes) + " but the file has " + str(size) + " bytes";
  return "";
}

/// The section header table: only after the segments, so that a cut file is reported by the first
/// segment it cuts (the table is usually at the very end).
std::string check_section_table(const Elf64_Ehdr& h, std::uint64_t size) {
  if (h.e_shnum == 0) {
    if (h.e_shoff != 0)
      return "e_shnum = 0 with e_shoff = " + str(h.e_shoff) + " (extended section numbering is not supported)";
    return "";
  }
  if (h.e_shentsize != sizeof(Elf64_Shdr))
    return "section header size e_shentsize = " + str(h.e_shentsize) + ", expected " + str(sizeof(Elf64_Shdr));
  if (h.e_shnum >= SHN_LORESERVE) return "e_shnum = " + str(h.e_shnum) + " sections, expected fewer than 65280";
  const std::uint64_t sh_bytes = std::uint64_t{h.e_shnum} * sizeof(Elf64_Shdr);
  if (!end_within(h.e_shoff, sh_bytes, size))
    return "truncated ELF: section header table (e_shoff = " + str(h.e_shoff) + ", e_shnum = " + str(h.e_shnum) +
           " entries) " + end_text(h.e_shoff, sh_bytes) + " but the file has " + str(size) + " bytes";
  if (h.e_shstrndx == SHN_UNDEF || h.e_shstrndx >= h.e_shnum)
    return "e_shstrndx = " + str(h.e_shstrndx) + " is not a section (e_shnum = " + str(h.e_shnum) + ")";
  return "";
}

std::string check_segments(const std::vector<Elf64_Phdr>& ph, std::uint64_t size) {
  std::size_t loads = 0;
  std::uint64_t lowest = UINT64_MAX, highest = 0;
  for (std::size_t i = 0; i < ph.size(); ++i) {
    const Elf64_Phdr& p = ph[i];
    if (p.p_filesz > 0 && !end_within(p.p_offset, p.p_filesz, size))
      return "truncated ELF: " + segment_label(i, p) + " " + end_text(p.p_offset, p.p_filesz) + " but the file has " +
             str(size) + " bytes";
    if (p.p_type != PT_LOAD) continue;
    ++loads;
    if (p.p_filesz > p.p_memsz)
      return segment_label(i, p) + ": file size " + str(p.p_filesz) + " exceeds its memory size " + str(p.p_memsz);
    if (p.p_memsz > UINT64_MAX - p.p_vaddr)
      return segment_label(i, p) + ": address range overflows (p_vaddr = " + str(p.p_vaddr) +
             ", p_memsz = " + str(p.p_memsz) + ")";
    lowest = std::min<std::uint64_t>(lowest, p.p_vaddr);
    highest = std::max<std::uint64_t>(highest, p.p_vaddr + p.p_memsz);
  }
  if (loads == 0) return "no PT_LOAD segment";
  if (highest - lowest > kMaxPluginMemoryBytes)
    return "the PT_LOAD segments span " + str(highest - lowest) + " bytes of memory, more than the limit of " +
           str(kMaxPluginMemoryBytes);
  return "";
}

/// Whether [vaddr, vaddr + length) lies in the file-backed part of one PT_LOAD segment.
bool in_loaded_file(const std::vector<Elf64_Phdr>& ph, std::uint64_t vaddr, std::uint64_t length) {
  for (const auto& p : ph)
    if (p.p_type == PT_LOAD && vaddr >= p.p_vaddr && vaddr - p.p_vaddr <= p.p_filesz &&
        length <= p.p_filesz - (vaddr - p.p_vaddr))
      return true;
  return false;
}

/// The loader reads the dynamic table and what its entries point to from the mapped segments: each
/// such address (with its size where the table gives one) must lie in file-backed memory.
std::string check_dynamic(int fd, const std::vector<Elf64_Phdr>& ph) {
  const Elf64_Phdr* dyn = nullptr;
  std::size_t index = 0;
  for (std::size_t i = 0; i < ph.size(); ++i)
    if (ph[i].p_type == PT_DYNAMIC) dyn = &ph[i], index = i;
  if (!dyn) return "no PT_DYNAMIC segment (not a shared object)";
  if (dyn->p_filesz > kMaxDynamicBytes)
    return segment_label(index, *dyn) + ": " + str(dyn->p_filesz) + " bytes, more than " + str(kMaxDynamicBytes);
  if (!in_loaded_file(ph, dyn->p_vaddr, dyn->p_filesz))
    return segment_label(index, *dyn) + " (p_vaddr = " + str(dyn->p_vaddr) + ", " + str(dyn->p_filesz) +
           " bytes) does not lie inside a loaded segment";
  std::vector<Elf64_Dyn> table(dyn->p_filesz / sizeof(Elf64_Dyn));
  if (!read_at(fd, table.data(), table.size() * sizeof(Elf64_Dyn), dyn->p_offset))
    return "cannot read the dynamic table at byte " + str(dyn->p_offset);
  auto value = [&](std::int64_t tag) -> std::optional<std::uint64_t> {
    for (const auto& d : table) {
      if (d.d_tag == DT_NULL) break;
      if (d.d_tag == tag) return d.d_un.d_val;
    }
    return std::nullopt;
  };
  struct Pointer {
    std::int64_t tag, size_tag;
    const char* name;
  };
  static constexpr Pointer kPointers[] = {{DT_STRTAB, DT_STRSZ, "DT_STRTAB"},
                                          {DT_SYMTAB, DT_NULL, "DT_SYMTAB"},
                                          {DT_HASH, DT_NULL, "DT_HASH"},
                                          {DT_GNU_HASH, DT_NULL, "DT_GNU_HASH"},
                                          {DT_RELA, DT_RELASZ, "DT_RELA"},
                                          {DT_REL, DT_RELSZ, "DT_REL"},
                                          {DT_JMPREL, DT_PLTRELSZ, "DT_JMPREL"},
                                          {DT_INIT_ARRAY, DT_INIT_ARRAYSZ, "DT_INIT_ARRAY"},
                                          {DT_FINI_ARRAY, DT_FINI_ARRAYSZ, "DT_FINI_ARRAY"},
                                          {DT_VERSYM, DT_NULL, "DT_VERSYM"},
                                          {DT_VERNEED, DT_NULL, "DT_VERNEED"},
                                          {DT_VERDEF, DT_NULL, "DT_VERDEF"},
                                          {DT_INIT, DT_NULL, "DT_INIT"},
                                          {DT_FINI, DT_NULL, "DT_FINI"}};
  for (const auto& p : kPointers) {
    const auto addr = value(p.tag);
    if (!addr) continue;
    const std::uint64_t length = p.size_tag == DT_NULL ? 1 : value(p.size_tag).value_or(0);
    if (!in_loaded_file(ph, *addr, length))
      return std::string("dynamic entry ") + p.name + " (address " + str(*addr) + ", " + str(length) +
             " bytes) does not lie inside the file-backed part of a PT_LOAD segment";
  }
  const std::uint64_t strsz = value(DT_STRSZ).value_or(0);
  for (const auto& d : table) {
    if (d.d_tag == DT_NULL) break;
    if ((d.d_tag == DT_NEEDED || d.d_tag == DT_SONAME || d.d_tag == DT_RPATH || d.d_tag == DT_RUNPATH) &&
        d.d_un.d_val >= strsz)
      return "dynamic entry " + str(static_cast<std::uint64_t>(d.d_tag)) + " names string offset " + str(d.d_un.d_val) +
             " beyond DT_STRSZ = " + str(strsz);
  }
  return "";
}

/// The string at `offset` of a string table section (a name), at most 64 characters; "" when the
/// offset is out of range.
std::string bounded_string(int fd, const Elf64_Shdr& names, std::uint32_t offset) {
  if (offset >= names.sh_size) return "";
  char buf[65] = {};
  const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(64, names.sh_size - offset));
  if (!read_at(fd, buf, n, names.sh_offset + offset)) return "";
  return std::string(buf, ::strnlen(buf, n));
}

std::string check_sections(int fd, const Elf64_Ehdr& h, const std::vector<Elf64_Shdr>& sh, std::uint64_t size) {
  // The name table first: every later message names its section.
  const Elf64_Shdr& names = sh[h.e_shstrndx];
  if (names.sh_type != SHT_STRTAB)
    return "section " + str(h.e_shstrndx) + " (e_shstrndx) has type " + str(names.sh_type) + ", not SHT_STRTAB";
  if (!end_within(names.sh_offset, names.sh_size, size))
    return "truncated ELF: section " + str(h.e_shstrndx) + " (section names) " +
           end_text(names.sh_offset, names.sh_size) + " but the file has " + str(size) + " bytes";
  for (std::size_t i = 1; i < sh.size(); ++i) {
    const Elf64_Shdr& s = sh[i];
    const std::string name = bounded_string(fd, names, s.sh_name);
    const std::string label = "section " + str(i) + " (" + (name.empty() ? "unnamed" : name) + ")";
    if (s.sh_type != SHT_NOBITS && s.sh_type != SHT_NULL && !end_within(s.sh_offset, s.sh_size, size))
      return "truncated ELF: " + label + " (sh_offset = " + str(s.sh_offset) + ", sh_size = " + str(s.sh_size) + ") " +
             end_text(s.sh_offset, s.sh_size) + " but the file has " + str(size) + " bytes";
    std::uint64_t entsize = 0;
    switch (s.sh_type) {
      case SHT_SYMTAB:
      case SHT_DYNSYM:
        entsize = sizeof(Elf64_Sym);
        break;
      case SHT_RELA:
        entsize = sizeof(Elf64_Rela);
        break;
      case SHT_REL:
        entsize = sizeof(Elf64_Rel);
        break;
      case SHT_DYNAMIC:
        entsize = sizeof(Elf64_Dyn);
        break;
      default:
        break;
    }
    if (entsize != 0 && (s.sh_entsize != entsize || s.sh_size % entsize != 0))
      return label + ": sh_entsize = " + str(s.sh_entsize) + " and sh_size = " + str(s.sh_size) +
             ", expected entries of " + str(entsize) + " bytes";
    if ((s.sh_type == SHT_SYMTAB || s.sh_type == SHT_DYNSYM) &&
        (s.sh_link == 0 || s.sh_link >= sh.size() || sh[s.sh_link].sh_type != SHT_STRTAB))
      return label + ": sh_link = " + str(s.sh_link) + " is not a string table section";
  }
  return "";
}

/// Opens without blocking (a FIFO) and refuses what is not a regular file; sets `size`.
std::string open_regular(const std::filesystem::path& file, Fd& fd, std::uint64_t& size) {
  fd.fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd.fd < 0) return std::string("cannot open: ") + std::strerror(errno);
  struct stat st {};
  if (::fstat(fd.fd, &st) != 0) return std::string("cannot stat: ") + std::strerror(errno);
  if (!S_ISREG(st.st_mode)) return std::string("not a regular file (") + io::file_kind(st.st_mode) + ")";
  size = static_cast<std::uint64_t>(st.st_size);
  return "";
}

}  // namespace

std::string check_elf(int fd, std::uint64_t size) {
  // The magic first, so that a short text file is "not an ELF file" rather than "truncated".
  unsigned char magic[SELFMAG] = {};
  const std::size_t magic_bytes = static_cast<std::size_t>(std::min<std::uint64_t>(SELFMAG, size));
  if (!read_at(fd, magic, magic_bytes, 0)) return "cannot read the ELF header";
  if (std::memcmp(magic, ELFMAG, magic_bytes) != 0 || size == 0) {
    char bytes[16];
    std::snprintf(bytes, sizeof bytes, "%02x %02x %02x %02x", magic[0], magic[1], magic[2], magic[3]);
    return "not an ELF file (first bytes " + std::string(bytes) + ", expected 7f 45 4c 46)";
  }
  if (size < sizeof(Elf64_Ehdr))
    return "truncated ELF: " + str(size) + " bytes, shorter than the " + str(sizeof(Elf64_Ehdr)) + "-byte ELF header";
  Elf64_Ehdr h{};
  if (!read_at(fd, &h, sizeof h, 0)) return "cannot read the ELF header";
  if (std::string why = check_header(h, size); !why.empty()) return why;
  std::vector<Elf64_Phdr> ph(h.e_phnum);
  if (!read_at(fd, ph.data(), ph.size() * sizeof(Elf64_Phdr), h.e_phoff))
    return "cannot read the program headers at byte " + str(h.e_phoff);
  if (std::string why = check_segments(ph, size); !why.empty()) return why;
  if (std::string why = check_dynamic(fd, ph); !why.empty()) return why;
  if (std::string why = check_section_table(h, size); !why.empty()) return why;
  if (h.e_shnum == 0) return "";
  std::vector<Elf64_Shdr> sh(h.e_shnum);
  if (!read_at(fd, sh.data(), sh.size() * sizeof(Elf64_Shdr), h.e_shoff))
    return "cannot read the section headers at byte " + str(h.e_shoff);
  return check_sections(fd, h, sh, size);
}

namespace {

/// check_plugin_file() on a descriptor that stays open, so that what is read next is the file that
/// was checked.
std::string open_and_check(const std::filesystem::path& file, Fd& fd) {
  std::uint64_t size = 0;
  if (std::string why = open_regular(file, fd, size); !why.empty()) return why;
  if (size == 0) return "empty file (0 bytes)";
  if (size > kMaxPluginFileBytes)
    return "file too large: " + str(size) + " bytes, a plugin is at most " + str(kMaxPluginFileBytes);
  return check_elf(fd.fd, size);
}

}  // namespace

std::string check_plugin_file(const std::filesystem::path& file) {
  Fd fd;
  return open_and_check(file, fd);
}

std::vector<std::string> exported_symbols(const std::filesystem::path& file, std::string_view prefix,
                                          std::size_t max_names) {
  std::vector<std::string> out;
  Fd fd;
  if (!open_and_check(file, fd).empty()) return out;
  Elf64_Ehdr h{};
  if (!read_at(fd.fd, &h, sizeof h, 0) || h.e_shnum == 0) return out;
  std::vector<Elf64_Shdr> sh(h.e_shnum);
  if (!read_at(fd.fd, sh.data(), sh.size() * sizeof(Elf64_Shdr), h.e_shoff)) return out;
  // check_elf() has put every table and its string table (sh_link) inside the file.
  for (const auto& s : sh) {
    if (s.sh_type != SHT_DYNSYM) continue;
    const Elf64_Shdr& strtab = sh[s.sh_link];
    constexpr std::size_t kChunk = 512;  // symbols read at a time: memory stays small
    std::vector<Elf64_Sym> syms;
    const std::uint64_t count = s.sh_size / sizeof(Elf64_Sym);
    for (std::uint64_t first = 0; first < count && out.size() < max_names; first += kChunk) {
      syms.resize(static_cast<std::size_t>(std::min<std::uint64_t>(kChunk, count - first)));
      if (!read_at(fd.fd, syms.data(), syms.size() * sizeof(Elf64_Sym), s.sh_offset + first * sizeof(Elf64_Sym)))
        return out;
      for (const auto& sym : syms) {
        const unsigned bind = ELF64_ST_BIND(sym.st_info);
        if (sym.st_shndx == SHN_UNDEF || (bind != STB_GLOBAL && bind != STB_WEAK) ||
            ELF64_ST_VISIBILITY(sym.st_other) != STV_DEFAULT || sym.st_name >= strtab.sh_size)
          continue;
        const std::string name = bounded_string(fd.fd, strtab, sym.st_name);
        if (name.compare(0, prefix.size(), prefix) == 0 && out.size() < max_names) out.push_back(name);
      }
    }
  }
  return out;
}

}  // namespace sailforce::host
