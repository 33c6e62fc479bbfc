#!/usr/bin/env bash
# `cmake --install` lays Mien.ofx.bundle, the five nodes, out as hosts look for it (under
# DESTDIR, so that the test touches nothing of the machine), removes the bundles of earlier
# builds, and the host finds the nodes there.
# Usage: install_test.sh BUILD_DIR MIEN_RENDER
set -uo pipefail
build=$1 render=$2
source "$(dirname "$0")/../support/shell_checks.sh"

folder=$(grep -o 'MIEN_OFX_INSTALL_DIR:PATH=.*' "$build/CMakeCache.txt" | cut -d= -f2)
[[ -n "$folder" ]] || { echo "FAIL: MIEN_OFX_INSTALL_DIR is not in the cache"; exit 1; }
# A bundle of an earlier build, which a host would list beside Mien.ofx.bundle: removed.
mkdir -p "$scratch/root$folder/MienFitFace.ofx.bundle/Contents/Linux-x86-64"
DESTDIR="$scratch/root" cmake --install "$build" --component ofx >"$scratch/log" 2>&1 ||
  { echo "FAIL: cmake --install: $(cat "$scratch/log")"; exit 1; }
bundle="$scratch/root$folder/Mien.ofx.bundle/Contents"
[[ -f "$bundle/Linux-x86-64/Mien.ofx" ]] || fail "no $bundle/Linux-x86-64/Mien.ofx"
[[ -f "$bundle/Info.plist" ]] || fail "no Info.plist"
[[ ! -e "$scratch/root$folder/MienFitFace.ofx.bundle" ]] || fail "the earlier build's MienFitFace.ofx.bundle was left"
OFX_PLUGIN_PATH="$scratch/root$folder" "$render" --list >"$scratch/list" 2>&1 || fail "--list: $(cat "$scratch/list")"
for node in TrackLandmarks FitFace RetimeDTW ExpressionFlow BoundaryBlend; do
  grep -q "org\.mien\.$node .*Mien\.ofx\.bundle" "$scratch/list" || fail "the host does not list org.mien.$node from the install: $(cat "$scratch/list")"
done
if ((failures)); then echo "$failures failed"; exit 1; fi
echo "install: Mien.ofx.bundle in $folder, its five nodes listed"
