// Where the roadtest command finds the data it ships: certification
// profiles and scenario suites live in share/roadtest/ beside bin/, both in an
// installed prefix (PREFIX/bin/roadtest, PREFIX/share/roadtest/...) and in
// the build tree (build/bin/roadtest, build/share/roadtest/..., copied there
// at configure time), so the default profile never depends on the working
// directory or on the source checkout.
//
// Example:
//   DataFile("/opt/roadtest/bin/roadtest", "profiles/development.json", "--profile");
//   // "/opt/roadtest/share/roadtest/profiles/development.json"
#pragma once

#include <filesystem>
#include <string>

#include "common/error.h"

namespace roadtest::tools {

/// The folder share/roadtest/ that belongs to the executable `self_exe`.
inline std::filesystem::path DataDir(const std::string& self_exe) {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::weakly_canonical(self_exe, ec);
  return (ec ? std::filesystem::path(self_exe) : exe).parent_path().parent_path() / "share" /
         "roadtest";
}

/// DataDir(self_exe) / `relative`. Throws common::Error [roadtest.usage.406]
/// naming the missing file and the option (`option`) that overrides it.
inline std::string DataFile(const std::string& self_exe, const std::string& relative,
                            const std::string& option) {
  const std::filesystem::path p = DataDir(self_exe) / relative;
  if (!std::filesystem::exists(p))
    throw common::Error("usage.406", "the default " + relative + " is not installed (" +
                                         p.string() + " does not exist); pass " + option + " PATH");
  return p.string();
}

}  // namespace roadtest::tools
