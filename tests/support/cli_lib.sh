# SPDX-License-Identifier: MIT
# Shared preamble of the CLI contract scripts (tests/*/*.sh), sourced as
#   source "$(dirname "$0")/../support/cli_lib.sh" "$1"
# Defines: sk (the sliverkit binary, absolute), fail (0; set to 1 by a failed check), tmp
# (a scratch directory removed on exit), check, expect_error.
set -u
sk=$(realpath "$1")
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

check() {  # check <description> <condition command...>
  local what=$1; shift
  if "$@"; then echo "ok   - $what"; else echo "FAIL - $what"; fail=1; fi
}

# expect_error <description> <message regex> <args...>: the command fails the way bad input
# must: exit code 2, exactly one line on stderr matching the regex, nothing on stdout.
expect_error() {
  local what=$1 pattern=$2; shift 2
  "$sk" "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  if [ "$rc" -eq 2 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -Eq -- "$pattern" "$tmp/err" && [ ! -s "$tmp/out" ]; then
    echo "ok   - $what: $(cat "$tmp/err")"
  else
    echo "FAIL - $what (rc=$rc, stderr: $(cat "$tmp/err"))"; fail=1
  fi
}
