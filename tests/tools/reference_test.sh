#!/usr/bin/env bash
# Test: docs/reference.md is what `swarmanoid query --markdown` prints for this build.
#   reference_test.sh SOURCE_DIR BINARY_DIR
set -euo pipefail
src="$1"; bin="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$bin/bin/swarmanoid" query --markdown > "$work/reference.md"
if ! diff -u "$src/docs/reference.md" "$work/reference.md" > "$work/diff"; then
  head -40 "$work/diff"
  echo "FAIL: docs/reference.md is out of date with the plugin registry: run scripts/update_reference"
  exit 1
fi
echo "reference: up to date"
