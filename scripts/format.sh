#!/usr/bin/env bash
# Formats every tracked .cpp/.hpp with clang-format 14 and the repository's .clang-format
# (except the paths listed in .format-exclude).
#
# Usage: scripts/format.sh            rewrite the files in place
#        scripts/format.sh --check    change nothing; list the files that are not formatted and
#                                     exit 1 if there are any (CI)
set -euo pipefail
cd "$(dirname "$0")/.."

check=0
case "${1:-}" in
  --check) check=1 ;;
  "") ;;
  *) echo "usage: $0 [--check]" >&2; exit 2 ;;
esac

clang_format=${CLANG_FORMAT:-clang-format-14}
if ! command -v "$clang_format" >/dev/null; then
  echo "format: $clang_format not found (apt-get install clang-format-14)" >&2
  exit 2
fi

# .format-exclude: paths left alone for now (comments with #).
mapfile -t files < <(git ls-files -- '*.cpp' '*.hpp' |
  grep -vxF -f <(grep -v '^#' .format-exclude 2>/dev/null || true) || true)
if [ "$check" = 0 ]; then
  printf '%s\0' "${files[@]}" | xargs -0 -n 50 "$clang_format" -i --style=file
  echo "format: ${#files[@]} files formatted"
  exit 0
fi

# One clang-format run per 50 files; each unformatted place is reported as
# "<file>:<line>:<col>: error: code should be clang-formatted".
mapfile -t unformatted < <(printf '%s\0' "${files[@]}" |
  xargs -0 -n 50 "$clang_format" --style=file --dry-run -Werror 2>&1 |
  sed -n 's/^\(.*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' | sort -u)
if [ "${#unformatted[@]}" -gt 0 ]; then
  echo "format: ${#unformatted[@]} of ${#files[@]} files are not formatted (run scripts/format.sh):"
  printf '  %s\n' "${unformatted[@]}"
  exit 1
fi
echo "format: all ${#files[@]} files formatted"
