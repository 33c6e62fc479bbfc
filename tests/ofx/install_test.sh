#!/usr/bin/env bash
# `cmake --install` lays the five bundles out as hosts look for them (under DESTDIR, so that
# the test touches nothing of the machine), and the host finds them there.
# Usage: install_test.sh BUILD_DIR MIEN_RENDER
set -uo pipefail
build=$1 render=$2
source "$(dirname "$0")/../support/shell_checks.sh"

DESTDIR="$scratch/root" cmake --install "$build" --component ofx >"$scratch/log" 2>&1 ||
  { echo "FAIL: cmake --install: $(cat "$scratch/log")"; exit 1; }
folder=$(grep -o 'MIEN_OFX_INSTALL_DIR:PATH=.*' "$build/CMakeCache.txt" | cut -d= -f2)
[[ -n "$folder" ]] || fail "MIEN_OFX_INSTALL_DIR is not in the cache"
for name in MienTrackLandmarks MienFitFace MienRetimeDTW MienExpressionFlow MienBoundaryBlend; do
  bundle="$scratch/root$folder/$name.ofx.bundle/Contents"
  [[ -f "$bundle/Linux-x86-64/$name.ofx" ]] || fail "$name: no $bundle/Linux-x86-64/$name.ofx"
  [[ -f "$bundle/Info.plist" ]] || fail "$name: no Info.plist"
done
OFX_PLUGIN_PATH="$scratch/root$folder" "$render" --list >"$scratch/list" 2>&1 || fail "--list: $(cat "$scratch/list")"
[[ $(grep -c 'org\.mien\.' "$scratch/list") -ge 5 ]] || fail "the host lists fewer than five nodes from the install: $(cat "$scratch/list")"
if ((failures)); then echo "$failures failed"; exit 1; fi
echo "install: five bundles in $folder, all listed"
