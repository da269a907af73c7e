#!/usr/bin/env bash
# Checks that every C++ file is formatted by the project's .clang-format
# (clang-format 14, Debian 12). Lists the files that are not; exit 1 then.
# Format them with: git ls-files '*.cc' '*.h' | xargs clang-format -i
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null || { echo "check-format: clang-format is missing (scripts/install-deps.sh)"; exit 2; }
bad=()
while IFS= read -r f; do
  clang-format --dry-run -Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done < <(git ls-files '*.cc' '*.h')
if [ ${#bad[@]} -ne 0 ]; then
  echo "check-format: ${#bad[@]} file(s) not formatted by .clang-format:"
  printf '  %s\n' "${bad[@]}"
  exit 1
fi
echo "check-format: all $(git ls-files '*.cc' '*.h' | wc -l) C++ files formatted"
