# Shared by scripts/demo and scripts/test: install what is missing, configure
# and build into build/ (binaries in build/bin/).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${ROADTEST_BUILD_DIR:-$ROOT/build}"
JOBS="${ROADTEST_JOBS:-$(nproc)}"

roadtest_build() {
  "$ROOT/scripts/install-deps"
  cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
  cmake --build "$BUILD" -j "$JOBS"
}
