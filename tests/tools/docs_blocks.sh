#!/usr/bin/env bash
# The docs' shell blocks run as written, in order, in a scratch folder laid
# out like a clone after `make demo` (the shipped data's folders and
# build-demo/ with the programs), so that the docs cannot rot:
# - docs/guide.md: every ```sh block, except one right after a line
#   "<!-- not run: why -->";
# - docs/commands/*.md: the blocks right after a line "<!-- runnable -->",
#   with the programs on the PATH as the guide's set-up puts them.
# The blocks of one file share one shell (an `export` carries on), each
# file its own. Env: FLANGE, FLANGE_RUN (binaries), SRCDIR (project).
set -u
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for d in profiles runtime tracks scans docs; do ln -s "$SRCDIR/$d" "$tmp/$d"; done
mkdir -p "$tmp/build-demo/tools" "$tmp/build-demo/runtime"
ln -s "$FLANGE" "$tmp/build-demo/tools/flange"
ln -s "$(dirname "$FLANGE")/flange-scan" "$tmp/build-demo/tools/flange-scan"
ln -s "$FLANGE_RUN" "$tmp/build-demo/runtime/flange-run"

# extract FILE MODE: the runnable blocks of FILE as one script, each block
# announced by its file and line (MODE all: every sh block but the marked
# ones; marked: only the marked ones)
extract() {
  awk -v file="$1" -v mode="$2" '
    /^```sh[[:space:]]*$/ && !inblock {
      inblock = 1
      run = (mode == "all") ? (prev !~ /^<!-- not run/) : (prev ~ /^<!-- runnable -->/)
      if (run) { n++; printf "echo \"--- %s:%d\" >&2\n", file, NR }
      next
    }
    /^```[[:space:]]*$/ && inblock { inblock = 0; prev = ""; next }
    inblock { if (run) print; next }
    { if ($0 !~ /^[[:space:]]*$/) prev = $0 }
    END { if (n == 0) exit 1 }
  ' "$SRCDIR/$1"
}

fails=0 blocks=0
files=(docs/guide.md)
for f in "$SRCDIR"/docs/commands/*.md; do files+=("docs/commands/$(basename "$f")"); done
for f in "${files[@]}"; do
  mode=marked
  [ "$f" = docs/guide.md ] && mode=all
  script=$(extract "$f" "$mode") || continue
  # the command pages assume the programs on the PATH, as the guide's set-up puts them
  [ "$mode" = marked ] && script="export PATH=\"\$PWD/build-demo/tools:\$PWD/build-demo/runtime:\$PATH\"
$script"
  blocks=$((blocks + $(grep -c '^echo "--- ' <<<"$script")))
  work="$tmp/work-$(basename "$f" .md)"
  mkdir "$work"
  for d in profiles runtime tracks scans docs build-demo; do ln -s "$tmp/$d" "$work/$d"; done
  # a clean environment but for the sanitizers' settings (their suppressions)
  if ! (cd "$work" && env -i HOME="$work" PATH=/usr/bin:/bin ASAN_OPTIONS="${ASAN_OPTIONS:-}" \
    LSAN_OPTIONS="${LSAN_OPTIONS:-}" UBSAN_OPTIONS="${UBSAN_OPTIONS:-}" bash -eo pipefail -c "$script") >"$tmp/log" 2>&1; then
    echo "FAIL $f: a block failed (the last '---' line names it):"
    tail -n 25 "$tmp/log"
    fails=$((fails + 1))
  fi
done
[ "$blocks" -gt 0 ] || { echo "FAIL: no runnable block found"; exit 1; }
if [ "$fails" -ne 0 ]; then echo "$fails doc file(s) failed"; exit 1; fi
echo "all $blocks doc blocks ran"
