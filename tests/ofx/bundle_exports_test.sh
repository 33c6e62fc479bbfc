#!/usr/bin/env bash
# Every OFX bundle built exports only the OpenFX entry points: `nm -D --defined-only` of its
# binary lists OfxGetNumberOfPlugins and OfxGetPlugin (and OfxSetHost if defined), nothing
# else. Anything more (C++ symbols of libmien, of the support layer, of the standard library)
# could bind to another bundle's copy in the same host.
# usage: bundle_exports_test.sh PLUGIN_DIR EXPECTED_BUNDLE...
set -euo pipefail
plugin_dir=$1
shift
status=0
for name in "$@"; do
  binary="$plugin_dir/$name.ofx.bundle/Contents/Linux-x86-64/$name.ofx"
  if [[ ! -f $binary ]]; then
    echo "missing bundle binary: $binary"
    status=1
    continue
  fi
  for file in Info.plist; do
    [[ -f "$plugin_dir/$name.ofx.bundle/Contents/$file" ]] || { echo "$name: no Contents/$file"; status=1; }
  done
  [[ -d "$plugin_dir/$name.ofx.bundle/Contents/Resources" ]] || { echo "$name: no Contents/Resources"; status=1; }
  symbols=$(nm -D --defined-only "$binary" | awk '{print $NF}' | sort)
  unexpected=$(grep -vxE 'OfxGetNumberOfPlugins|OfxGetPlugin|OfxSetHost' <<<"$symbols" || true)
  if [[ -n $unexpected ]]; then
    echo "$name exports more than the OFX entry points:"
    echo "$unexpected" | head -20
    status=1
  fi
  for needed in OfxGetNumberOfPlugins OfxGetPlugin; do
    grep -qx "$needed" <<<"$symbols" || { echo "$name does not export $needed"; status=1; }
  done
  echo "$name: $(tr '\n' ' ' <<<"$symbols")"
done
exit $status
