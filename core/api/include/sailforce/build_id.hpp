#pragma once
/// \file
/// SAILFORCE_BUILD_ID: the build fingerprint, assembled by the preprocessor in each translation
/// unit that includes this header. A plugin whose fingerprint differs from the host's (another
/// compiler major, libstdc++ ABI, Eigen version or alignment, spdlog/fmt version) is refused
/// instead of crashing on, say, a misaligned Eigen member (built with -mavx or -march=native?).

#include <sailforce/plugin_abi.h>

#include <fmt/core.h>
#include <spdlog/version.h>
#include <Eigen/Core>

#include <string>

#if defined(__clang__)
#define SAILFORCE_BUILD_COMPILER_ "clang-" SAILFORCE_PP_STR(__clang_major__)
#elif defined(__GNUC__)
#define SAILFORCE_BUILD_COMPILER_ "gcc-" SAILFORCE_PP_STR(__GNUC__)
#else
#define SAILFORCE_BUILD_COMPILER_ "unknown-compiler"
#endif

#ifdef _GLIBCXX_USE_CXX11_ABI
#define SAILFORCE_BUILD_CXXABI_ "cxx11abi-" SAILFORCE_PP_STR(_GLIBCXX_USE_CXX11_ABI)
#else
#define SAILFORCE_BUILD_CXXABI_ "cxx11abi-none"
#endif

#define SAILFORCE_BUILD_ID \
  SAILFORCE_BUILD_COMPILER_ "|" SAILFORCE_BUILD_CXXABI_ "|eigen-" SAILFORCE_PP_STR(             \
      EIGEN_WORLD_VERSION) "." SAILFORCE_PP_STR(EIGEN_MAJOR_VERSION) "." SAILFORCE_PP_STR(       \
      EIGEN_MINOR_VERSION) "|align-" SAILFORCE_PP_STR(EIGEN_MAX_ALIGN_BYTES) "|spdlog-"          \
      SAILFORCE_PP_STR(SPDLOG_VER_MAJOR) "." SAILFORCE_PP_STR(SPDLOG_VER_MINOR) "|fmt-"           \
      SAILFORCE_PP_STR(FMT_VERSION) "|api-" SAILFORCE_PP_STR(SAILFORCE_FORCE_PLUGIN_ABI) "." SAILFORCE_PP_STR(SAILFORCE_FORCE_API_REVISION)
