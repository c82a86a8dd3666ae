// Shared by the libFuzzer targets of tests/fuzz/ (docs/fuzzing.md). The log
// readers and loaders take a path, so each input is written to one file per
// process (in $TMPDIR, else /dev/shm, else /tmp) and the public entry point
// is called on it, exactly as `roadtest` would.
//
// A roadtest::common::Error is the expected answer to bad input. Any other
// exception escapes the target, and libFuzzer reports it as a crash: an
// input must never end in internal.900.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "common/error.h"

namespace roadtest::fuzz {

/// Writes the input to this process's scratch file (suffix `ext`, e.g. ".csv").
inline const std::string& WriteInput(const std::uint8_t* data, std::size_t size, const char* ext) {
  static const std::string path = [ext] {
    std::string dir = "/tmp";
    if (const char* t = std::getenv("TMPDIR"); t != nullptr && *t != '\0') {
      dir = t;
    } else if (std::filesystem::is_directory("/dev/shm")) {
      dir = "/dev/shm";
    }
    return dir + "/roadtest-fuzz-" + std::to_string(::getpid()) + ext;
  }();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path;
}

/// Runs `f`; a roadtest::common::Error (bad input, clearly reported) is fine.
template <typename F>
void Run(F&& f) {
  try {
    f();
  } catch (const common::Error&) {
  }
}

}  // namespace roadtest::fuzz
