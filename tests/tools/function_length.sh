#!/bin/bash
# No function of runtime/ or tools/ over 150 lines (a long function is split
# by what it does). Measures the definitions clang-format starts at column 0
# (free functions and members defined outside their class), from their
# first line to the "}" at column 0 that closes them. SRCDIR: the project.
set -u
cd "$SRCDIR" || exit 1
limit=150
files=$(find runtime tools -name '*.cc' | sort)
long=$(awk -v limit=$limit '
  FNR == 1 { inside = 0; cand = 0 }
  !inside && /^[A-Za-z]/ && !/^(namespace|using|template|typedef|extern)/ &&
      !/^(struct|class|enum|union) [A-Za-z_]+( final)? *(:.*)?\{$/ && !/;$/ { cand = FNR; name = $0 }
  !inside && cand && /\{$/ { inside = 1; start = cand; cand = 0; next }
  !inside && /;$/ { cand = 0 }
  /^\}/ { if (inside && FNR - start + 1 > limit)
            printf "%s:%d: %d lines: %s\n", FILENAME, start, FNR - start + 1, substr(name, 1, 70)
          inside = 0; cand = 0 }' $files)
if [ -n "$long" ]; then
  echo "function_length: functions over $limit lines:"
  echo "$long"
  exit 1
fi
echo "function_length: every function of runtime/ and tools/ within $limit lines ($(echo "$files" | wc -l) files)"
