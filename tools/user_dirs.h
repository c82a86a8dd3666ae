// Where roadtest keeps what belongs to the person running it, not to a run:
// the road-test CA and the development signing key, under the user's
// configuration folder ($XDG_CONFIG_HOME/roadtest, else ~/.config/roadtest),
// outside every output folder.
#pragma once

#include <cstdlib>
#include <string>

#include "common/error.h"

namespace roadtest::tools {

/// $XDG_CONFIG_HOME/roadtest, else $HOME/.config/roadtest. Throws
/// common::Error [roadtest.usage.409] when neither variable is set.
inline std::string UserConfigDir() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  if (xdg != nullptr && *xdg != '\0') return std::string(xdg) + "/roadtest";
  const char* home = std::getenv("HOME");
  if (home != nullptr && *home != '\0') return std::string(home) + "/.config/roadtest";
  throw common::Error("usage.409",
                      "neither XDG_CONFIG_HOME nor HOME is set: pass --ca DIR (and --key KEY)");
}

/// The default road-test CA folder.
inline std::string DefaultCaDir() { return UserConfigDir() + "/ca"; }

}  // namespace roadtest::tools
