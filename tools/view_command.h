// `roadtest view`: the browser view of a finished road test (RUN_DIR) or of
// a post-mission evaluation (--tracks FILE... --evaluation JSON), replayed
// in the page (docs/view.md); and the --view flags that `roadtest run` and
// `roadtest evaluator` share for the live view.
//
// Exit codes: 0 served until interrupted (or --serve-s elapsed); 2 bad
// input or usage (view.80x, input.2xx), the message naming the file.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "service/view_server.h"

namespace roadtest::tools {

/// --view[=PORT], --view-bind ADDR, --view-linger S.
struct ViewFlags {
  /// --view's value: none without --view, "8088" for --view alone; "0":
  /// any free port.
  std::optional<std::string> port;
  std::string bind = "127.0.0.1";
  double linger_s = 0.0;  ///< keep serving this long after the verdict, s

  /// The view's options, or nullopt without --view. Throws common::Error
  /// usage.412 for a negative --view-linger, usage.414 for a port that is
  /// not a number in [0, 65535].
  std::optional<service::ViewOptions> Options() const;
};

struct ViewCommandOptions {
  std::string run_dir;              ///< a `roadtest run --out` folder, or empty
  std::vector<std::string> tracks;  ///< --tracks (with --evaluation)
  std::string evaluation;           ///< --evaluation: `roadtest evaluate --json` output
  int port = 8088;                  ///< 0: any free port
  std::string bind = "127.0.0.1";
  double serve_s = 0.0;  ///< > 0: stop after this long (wall time, s); 0: until interrupted
};

int RunView(const ViewCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace roadtest::tools
