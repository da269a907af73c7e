# Shared by the CLI test scripts (tests/tools/cli_*.sh): a scratch folder
# with the shared inputs (made once by cli_inputs.sh, the CTest fixture
# "cli"), and the checks. Env: FLANGE (binary), REFDIR (reference data),
# SRCDIR (project), INPUTS (the fixture's folder).
set -u
fails=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if [ -n "${INPUTS:-}" ] && [ -d "$INPUTS" ]; then cp -r "$INPUTS"/. "$tmp"/; fi
check() {  # check NAME EXPECTED_RC CMD...
  local name=$1 want=$2; shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  if [ "$rc" -ne "$want" ]; then
    echo "FAIL $name: exit $rc, expected $want"; cat "$tmp/err"; fails=$((fails+1))
  fi
}
one_line_error() {  # the last command wrote exactly one line to stderr containing $1
  local n; n=$(wc -l <"$tmp/err")
  if [ "$n" -ne 1 ] || ! grep -qF -- "$1" "$tmp/err"; then
    echo "FAIL $2: stderr should be one line containing '$1':"; cat "$tmp/err"; fails=$((fails+1))
  fi
}
finish() {
  if [ "$fails" -ne 0 ]; then echo "$fails CLI check(s) failed"; exit 1; fi
  echo "all CLI checks passed"
}
