# Shared by scripts/demo and scripts/test: install what is missing, configure
# and build into build/ (binaries in build/bin/). Both build with warnings as
# errors (ROADTEST_WERROR=ON; a plain cmake build has it off), so running one
# after the other rebuilds nothing.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${ROADTEST_BUILD_DIR:-$ROOT/build}"
JOBS="${ROADTEST_JOBS:-$(nproc)}"

roadtest_build() {
  "$ROOT/scripts/install-deps"
  cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DROADTEST_WERROR=ON "$@" >/dev/null
  cmake --build "$BUILD" -j "$JOBS"
}
