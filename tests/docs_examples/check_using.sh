#!/usr/bin/env bash
# docs/using.md shows tests/consumer/project/*.cpp word for word: each ```cpp block whose first
# line names a file under tests/consumer/project must equal that file.
set -u
root=$1
failures=0 blocks=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
awk -v dir="$tmp" '
  /^```cpp$/ { inblock = 1; n++; file = dir "/block_" n; next }
  /^```$/ && inblock { inblock = 0; close(file); next }
  inblock { print > file }' "$root/docs/using.md"
for b in "$tmp"/block_*; do
  first=$(head -n 1 "$b")
  case "$first" in
    "// tests/consumer/project/"*) ;;
    *) continue ;;
  esac
  blocks=$((blocks + 1))
  src="$root/${first#// }"
  if diff -q "$b" "$src" > /dev/null; then echo "ok: $src"; else echo "FAIL: docs/using.md differs from $src"; failures=$((failures + 1)); fi
done
[ $blocks -ge 3 ] || { echo "FAIL: only $blocks program blocks in docs/using.md"; failures=$((failures + 1)); }
echo "$blocks blocks, $failures differ"
exit $((failures > 0))
