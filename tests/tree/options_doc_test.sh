#!/usr/bin/env bash
# docs/options.md is `mien options`, the stages' option tables as Markdown: this test fails
# when a table changed and the reference was not regenerated (or the file was edited by hand).
# Usage: options_doc_test.sh MIEN SOURCE_DIR
set -u
mien=$1 doc=$2/docs/options.md
generated=$(mktemp)
trap 'rm -f "$generated"' EXIT
"$mien" options >"$generated" || { echo "FAIL: mien options failed"; exit 1; }
[[ -s $generated ]] || { echo "FAIL: mien options printed nothing"; exit 1; }
if ! diff -u "$doc" "$generated"; then
  echo "FAIL: docs/options.md differs from \`mien options\` (above: - the file, + the tables);"
  echo "      regenerate it: build/tools/mien options > docs/options.md"
  exit 1
fi
echo "options doc: docs/options.md is the tables' ($(grep -c '^| `' "$doc") options)"
