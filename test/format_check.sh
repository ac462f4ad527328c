#!/bin/sh
# format_check.sh CLANG_FORMAT SOURCE_DIR
# Fails, naming each file and the fix, when any of our C++ sources differs from what
# clang-format makes of it (.clang-format; the on-robot folders have their own, C++98).
set -u
clang_format=$1 source_dir=$2
if [ -z "$clang_format" ] || ! command -v "$clang_format" >/dev/null 2>&1; then
  echo "FAIL: clang-format not found (tools/install-deps.sh installs Debian's clang-format)"
  exit 1
fi
cd "$source_dir" || exit 1
files=$(find core robot sim bridge tools test \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' -o -name '*.cc' \) \
        -not -path 'robot/openr/MS/*' | sort)
[ -n "$files" ] || { echo "FAIL: no sources found under $source_dir"; exit 1; }
bad=""
for f in $files; do
  "$clang_format" --dry-run -Werror "$f" >/dev/null 2>&1 || bad="$bad $f"
done
if [ -n "$bad" ]; then
  echo "FAIL: not formatted:$bad"
  echo "fix: $clang_format -i$bad"
  exit 1
fi
echo "formatted: $(echo "$files" | wc -l) files ($("$clang_format" --version))"
