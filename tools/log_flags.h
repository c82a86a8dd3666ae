// The logging options every long-running roadtest command takes
// (--log-level, --log-file), and how they become common::LogOptions.
#pragma once

#include <optional>
#include <string>

#include "common/log.h"

namespace roadtest::tools {

struct LogFlags {
  std::string level = "info";  ///< --log-level: trace | debug | info | warn | error | off
  /// --log-file: where the log file goes; unset = the command's default
  /// (OUT/<component>.log), empty = no log file (console only).
  std::optional<std::string> file;

  /// The options for component `component` whose default log file is
  /// `default_file` (empty: none).
  common::LogOptions For(const std::string& component, const std::string& session,
                         const std::string& default_file) const {
    return {.component = component,
            .level = level,
            .file = file.value_or(default_file),
            .session = session};
  }
};

}  // namespace roadtest::tools
