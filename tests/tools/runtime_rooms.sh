#!/bin/bash
# The runtime's rooms (docs/design.md): runtime/src holds only folders, each
# a room whose public headers sit in runtime/include/flange/runtime/<room>;
# a room includes only its own headers and those of the rooms below it
# (common, integrator < contact < track < vehicle < run), the files'
# include graph has no loop (a file never includes, through its header,
# the module that includes it), and no runtime file exceeds 400 lines.
# SRCDIR: the project's source folder.
set -u
cd "$SRCDIR/runtime" || exit 1
fail=0
say() { echo "runtime_rooms: $*"; fail=1; }
declare -A LEVEL=([common]=0 [integrator]=0 [contact]=1 [track]=2 [vehicle]=3 [run]=4)

for f in src/* include/flange/runtime/*; do
  [ -d "$f" ] || say "$f: a file at the top level (every file belongs in a room)"
  room=$(basename "$f")
  [ -d "$f" ] && [ -z "${LEVEL[$room]+x}" ] && say "$f: a room the rules do not know (tests/tools/runtime_rooms.sh)"
done

edges=$(mktemp)
trap 'rm -f "$edges"' EXIT
while IFS= read -r f; do
  case "$f" in
    src/*) room=$(echo "$f" | cut -d/ -f2) ;;
    include/*) room=$(echo "$f" | cut -d/ -f4) ;;
  esac
  module="$room/$(basename "${f%.*}")"
  echo "$module $module" >>"$edges"
  lines=$(wc -l <"$f")
  [ "$lines" -gt 400 ] && say "runtime/$f: $lines lines (at most 400)"
  while IFS= read -r inc; do
    case "$inc" in
      flange/runtime/*)
        to_room=$(echo "$inc" | cut -d/ -f3)
        to="$to_room/$(basename "${inc%.h}")" ;;
      */*) continue ;;  # another library's header
      *) to="$room/$(basename "${inc%.h}")"; to_room=$room ;;
    esac
    [ -z "${LEVEL[$to_room]+x}" ] && { say "runtime/$f includes $inc: no such room"; continue; }
    [ "${LEVEL[$to_room]}" -gt "${LEVEL[$room]}" ] && say "runtime/$f ($room) includes $inc: a room above it"
    [ "$room" = common ] && [ "$to_room" = integrator ] && say "runtime/$f (common) includes $inc"
    [ "$room" = integrator ] && [ "$to_room" = common ] && say "runtime/$f (integrator) includes $inc"
    [ "$to" != "$module" ] && echo "$module $to" >>"$edges"
  done < <(sed -n 's/^#include "\([^"]*\)".*/\1/p' "$f")
done < <(find src include -name '*.cc' -o -name '*.h' | sort)

if ! tsort "$edges" >/dev/null 2>"$edges.loop"; then
  say "the include graph has a loop: $(grep -v 'input contains a loop' "$edges.loop" | sed 's/^tsort: //' | tr '\n' ' ')"
fi
rm -f "$edges.loop"
[ $fail = 0 ] && echo "runtime_rooms: $(find src -name '*.cc' | wc -l) sources in $(ls src | wc -l) rooms, layered, no loop"
exit $fail
