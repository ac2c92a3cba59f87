# SPDX-License-Identifier: MIT
# Provenance stamps of the committed reports (issue 15, "staleness cannot land"); sourced by
# the scripts that write a report.  The stamp names the last commit that changed the code
# producing the report: src/, CMakeLists.txt, cmake/ and the script(s) given.
#   provenance_require_clean SCRIPT...   exit 2 when that code has uncommitted changes (a
#                                        report is made from a clean tree; set
#                                        SLIVERKIT_ALLOW_DIRTY=1 for a trial run, and the
#                                        stamp then says "-dirty")
#   provenance_require_binary BIN        exit 2 unless BIN was built from this checkout's code
#                                        (the "code HASH" of its --version)
#   provenance_binary BUILD_DIR          the sliverkit binary of BUILD_DIR, after checking it is
#                                        built and from this checkout's code (else exit 2)
#   provenance_code SCRIPT...            the stamp's hash (short), "-dirty" appended if so
#   provenance_line SCRIPT...            the report's line: "Code revision `HASH` (the last
#                                        commit to src/, CMakeLists.txt, cmake/ and SCRIPT...)."
# tests/canary/provenance.sh checks every committed report's stamp.
provenance_root() { git -C "$(dirname "${BASH_SOURCE[0]}")/.." rev-parse --show-toplevel; }
provenance_paths() {
  local root; root=$(provenance_root)
  local p
  printf '%s\n' src CMakeLists.txt cmake
  for p in "$@"; do realpath --relative-to="$root" "$p"; done
}
provenance_dirty() {
  local root; root=$(provenance_root)
  [ -n "$(git -C "$root" status --porcelain --untracked-files=no -- $(provenance_paths "$@"))" ]
}
provenance_code() {
  local root; root=$(provenance_root)
  local h; h=$(git -C "$root" log -1 --format=%h -- $(provenance_paths "$@"))
  if provenance_dirty "$@"; then h="$h-dirty"; fi
  printf '%s' "$h"
}
provenance_require_clean() {
  if provenance_dirty "$@" && [ "${SLIVERKIT_ALLOW_DIRTY:-0}" != 1 ]; then
    echo "$(basename "$0"): the code producing this report has uncommitted changes (git status -- src CMakeLists.txt cmake $*); commit first, or set SLIVERKIT_ALLOW_DIRTY=1 for a trial run" >&2
    exit 2
  fi
}
provenance_require_binary() {  # BIN: built from this checkout's code (its --version's "code HASH")
  local root; root=$(provenance_root)
  local want; want=$(provenance_code)
  local have; have=$("$1" --version 2>/dev/null)
  case "$have" in *", code $want)"*) ;;
    *) echo "$(basename "$0"): $1 is '$have', not built from the code of this checkout (code $want): rebuild first" >&2; exit 2 ;;
  esac
}
provenance_line() {
  local names; names=$(provenance_paths "$@" | tail -n +4 | paste -sd, - | sed 's/,/, /g')
  printf 'Code revision `%s` (the last commit to src/, CMakeLists.txt, cmake/%s).' "$(provenance_code "$@")" "${names:+ and $names}"
}
provenance_binary() {  # BUILD_DIR: prints BUILD_DIR/sliverkit once checked
  local bin=$1/sliverkit
  [ -x "$bin" ] || { echo "$(basename "$0"): $bin not built (run scripts/bootstrap.sh)" >&2; exit 2; }
  provenance_require_binary "$bin"
  printf '%s' "$bin"
}
