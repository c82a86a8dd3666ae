// Writing files so that nothing half-written is ever left behind, and with
// private modes whatever the umask: the road test's evidence (dossier,
// signatures, logs) is read by the certifier, not by every user of the host.
//
// Example:
//   common::MakePrivateDirs("out/observed");               // 0700 each
//   common::WriteFileAtomically("out/dossier.json", text);  // out/dossier.json.tmp.PID, then
//   rename
#pragma once

#include <sys/types.h>

#include <string>
#include <string_view>

namespace roadtest::common {

/// Files the road test writes: owner read/write only.
inline constexpr mode_t kPrivateFileMode = 0600;
/// Folders the road test creates: owner only.
inline constexpr mode_t kPrivateDirMode = 0700;

/// Writes `content` to `path` through a temporary file beside it (`path`.tmp.PID),
/// flushed to disk, then renamed over `path`: readers see the old file or the
/// whole new one. The file gets `mode` regardless of the umask. Throws
/// common::Error [roadtest.output.301] naming the path and the system's reason
/// (e.g. "No space left on device"); the temporary file is removed and `path`
/// is untouched.
void WriteFileAtomically(const std::string& path, std::string_view content,
                         mode_t mode = kPrivateFileMode);

/// Creates `dir` and its missing parents with `mode` (folders that exist keep
/// theirs). Throws common::Error [roadtest.output.301] naming the folder.
void MakePrivateDirs(const std::string& dir, mode_t mode = kPrivateDirMode);

}  // namespace roadtest::common
