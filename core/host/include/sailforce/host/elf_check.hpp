#pragma once
/// \file
/// A plugin file is checked before dlopen() sees it: the dynamic loader maps segments with mmap and
/// trusts their sizes, so a truncated file (an interrupted copy) dies with SIGBUS inside dlopen, and
/// a junk header claiming 1 GiB tables makes a symbol reader allocate 1 GiB. These checks read the
/// file with bounded pread() only; none of the file's own sizes is trusted before it is compared
/// with the file's length.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace sailforce::host {

/// Larger files are refused unread: the shipped plugins are well under 1 MB in a Release build.
inline constexpr std::uint64_t kMaxPluginFileBytes = 256ull << 20;
/// The loader reserves the whole span of the loadable segments; a plugin needs far less.
inline constexpr std::uint64_t kMaxPluginMemoryBytes = 1ull << 30;

/// Why `file` must not be handed to dlopen(), or "" when it may. Opens with O_NONBLOCK (a FIFO must
/// not block the caller) and follows symbolic links; refuses what is not a regular file, an empty
/// or oversized file, and anything check_elf() refuses. A missing file is refused too ("cannot
/// open: No such file or directory").
std::string check_plugin_file(const std::filesystem::path& file);

/// Why the ELF image of `size` bytes behind `fd` is not a shared object this host can load, or "".
/// Checks the ELF header against the host (class, byte order, version, machine, ET_DYN), that the
/// program header table and every segment's file range lie inside the file, that the PT_LOAD
/// segments are sane (file size within memory size, bounded span), that PT_DYNAMIC lies inside a
/// PT_LOAD and its entries point into file-backed memory, and that the section header table and
/// every section with file contents lie inside the file with the entry sizes their types require.
/// Messages give the offending index, name and values, e.g.
/// `truncated ELF: segment 2 (PT_LOAD) ends at byte 123456 but the file has 4096 bytes`.
std::string check_elf(int fd, std::uint64_t size);

/// Names of the defined, exported symbols in the .dynsym of `file` that start with `prefix` (at
/// most `max_names`, each cut at 64 characters); empty when the file fails check_plugin_file().
/// A bounded replacement for boost::dll::library_info, which sizes its buffers by the section
/// headers and follows string offsets unchecked.
std::vector<std::string> exported_symbols(const std::filesystem::path& file, std::string_view prefix,
                                          std::size_t max_names = 64);

}  // namespace sailforce::host
