#pragma once
/// @file
/// Versions for run.json: the source tree's git commit, ns-3's version, the allocator.

#include <string>

namespace skyroad {

/// `git describe --always --dirty --abbrev=40` of the source tree, or "unknown".
std::string GitCommit();
/// The ns-3 version the program was built against (from pkg-config).
std::string Ns3Version();
/// The malloc this process runs on: "jemalloc" when jemalloc's replaces glibc's (the skyroad
/// program, CMake option SKYROAD_JEMALLOC), else "glibc".
std::string Allocator();

}  // namespace skyroad
