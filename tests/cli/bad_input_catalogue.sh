#!/usr/bin/env bash
# The bad-input catalogue (issue 17): each case runs the `mien` command line on a bad input
# and asserts its exit status, a fragment of its message, and that every file that existed
# before is unchanged (checksums of regular files; kind and link target of everything
# else, so a FIFO replaced by a file or a leftover temporary shows). Needs no data: the
# cases are refused before a model or a frame is read, or use files made here.
# Usage: bad_input_catalogue.sh MIEN_BINARY
set -uo pipefail
mien=$(realpath "$1")
here=$(dirname "$(realpath "$0")")
work=$(mktemp -d "${TMPDIR:-/tmp}/mien-catalogue-XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
# expect NAME STATUS FRAGMENT COMMAND... and the other checks (big/ is compared by kind only).
source "$here/../support/catalogue_checks.sh"

# A valid 68-point landmark track of two frames.
landmarks_json() {
  local points="" k
  for ((k = 0; k < 68; ++k)); do points+="${points:+,}[$((100 + k)).5,$((120 + k % 17)).25]"; done
  printf '{"schema":"mien.landmarks","version":1,"point_count":68,"image_size":[360,288],'
  printf '"source":"catalogue","frames":[{"frame":1,"points":[%s]},{"frame":2,"points":[%s]}%s]}\n' \
    "$points" "$points" "${1:-}"
}
# N nested lists.
nested() { printf "%${1}s" | tr ' ' '['; printf "%${1}s" | tr ' ' ']'; }
# A 32-bit little-endian word (the inner printf spells the escapes, the outer one makes bytes).
le32() {
  printf "$(printf '\\x%02x\\x%02x\\x%02x\\x%02x' $(($1 & 255)) $((($1 >> 8) & 255)) \
    $((($1 >> 16) & 255)) $((($1 >> 24) & 255)))"
}
# A model file whose checksum is valid and whose counts are not: 3 vertices, E = I = 1,
# LANDMARKS landmarks, TRIANGLES triangles, one vertex per contour chain; every number 0.0,
# or NaN with a fifth argument.
tiny_model() {
  local landmarks=$1 triangles=$2 ints k
  local metadata='{"expression_names":[]} '  # padded to a multiple of 4
  ints=$((3 * triangles + landmarks + 2))
  {
    printf '%s' "$metadata"
    for ((k = 0; k < 20; ++k)); do  # mean, core, neutral expression, mean identity
      if [[ -n ${4:-} ]]; then printf '\x00\x00\xc0\x7f'; else printf '\0\0\0\0'; fi
    done
    for ((k = 0; k < ints; ++k)); do le32 $((k % 3)); done
  } >payload.bin
  local size crc
  size=$(stat -c %s payload.bin)
  crc=$(gzip -c payload.bin | tail -c 8 | head -c 4 | od -An -tu4 | tr -d ' ')
  {
    printf 'MIENMDL\0'
    for value in 1 0 3 1 1 0 0 "$triangles" "$landmarks" 1 1 1 ${#metadata} "$crc"; do le32 "$value"; done
    le32 "$size"
    le32 0
    cat payload.bin
  } >"$3"
  rm payload.bin
}

# A fit sidecar of two frames for the model file $1 (E = I = 1), with β of frame 2 as $2.
fit_json() {
  local crc frame
  crc=$(od -An -tx4 -j60 -N4 "$1" | tr -d ' ')  # the header's payload CRC-32
  frame='"pose":{"pitch_degrees":0,"yaw_degrees":0,"roll_degrees":0,"scale":1,"translation":[180,144]},"residual_px":0.5,"pose_interpolated":false'
  printf '{"schema":"mien.fit","version":1,"model":{"name":"tiny","checksum":"%s","expression_modes":1,' "$crc"
  printf '"identity_modes":1},"landmarks":{"file":"track.json","checksum":"00000000"},"frame_range":[1,2],'
  printf '"image_size":[360,288],"options":{},"gamma":[0],"stop_reason":"catalogue","frames":['
  printf '{"frame":1,"beta":[0.5],%s},{"frame":2,"beta":[%s],%s}],"energies":[]}\n' "$frame" "$2" "$frame"
}
# An EXR whose header announces a WIDTH x HEIGHT data window: a real 4x4 file from oiiotool,
# its dataWindow attribute rewritten, and room for the longer chunk table appended.
huge_exr() {
  local at
  oiiotool --pattern constant:color=0.5 4x4 1 -d half --compression zip -o "$3" || return 1
  at=$(grep -obUaP 'dataWindow\x00box2i\x00' "$3" | cut -d: -f1)
  { le32 0; le32 0; le32 $(($1 - 1)); le32 $(($2 - 1)); } |
    dd of="$3" bs=1 seek=$((at + 21)) conv=notrunc status=none  # name, type, size: 21 bytes
  truncate -s +$((($2 + 15) / 16 * 8)) "$3"
}

landmarks_json >track.json
printf '{"schema":"mien.fit"}\n' >shot.fit.json   # never parsed: the cases stop before
printf 'model' >model.mienmodel
mkdir -p plates folder.json sub
for f in 1 2 3; do printf 'exr %s' "$f" >"plates/plate.000$f.exr"; done
mkfifo pipe.json

echo "# 1. output path kinds"
expect "FIFO as output" 1 "is a FIFO" "$mien" landmarks convert track.json -o pipe.json
expect "directory as output" 1 "is a directory" "$mien" landmarks convert track.json -o folder.json
ln -s pipe.json link-to-pipe.json
expect "link to a FIFO as output" 1 "is a FIFO" "$mien" landmarks convert track.json -o link-to-pipe.json
expect "output in a missing folder names the file" 1 "no/such/out.json: cannot write: the folder" \
  "$mien" landmarks convert track.json -o no/such/out.json
# A link is written through: the link stays, its target is replaced, no temporary is left.
printf 'old' >sub/target.json
ln -s sub/target.json link.json
if "$mien" landmarks convert track.json -o link.json >/dev/null 2>&1 && [[ -L link.json ]] &&
  grep -q '"mien.landmarks"' sub/target.json && [[ -z $(find . -name '*mien-tmp*') ]]; then
  echo "ok - symbolic link written through to its target"
  passed=$((passed + 1))
else
  fail "symbolic link written through to its target" "link replaced or target not written"
fi
rm link.json sub/target.json

echo "# 2. outputs that are inputs (and '-', refused by the same early check)"
expect "'-' as output" 1 "standard output" \
  "$mien" fit --landmarks track.json --out - --model model.mienmodel
ln track.json hard-link.json
ln -s track.json alias.json
expect "convert -o its input" 1 "is also an input" "$mien" landmarks convert track.json -o track.json
expect "convert -o a hard link of its input" 1 "is the same file as the input" \
  "$mien" landmarks convert track.json -o hard-link.json
expect "convert -o a symbolic link to its input" 1 "is the same file as the input" \
  "$mien" landmarks convert track.json -o alias.json
expect "fit --out = the landmarks" 1 "is also an input" \
  "$mien" fit --landmarks track.json --out track.json --model model.mienmodel
expect "fit --plot = --out" 1 "is the same file as the output" \
  "$mien" fit --landmarks track.json --out new.fit.json --plot new.fit.json --model model.mienmodel
expect "retime -o = the fit" 1 "is also an input" \
  "$mien" retime --fit shot.fit.json --alpha 0.5 -o shot.fit.json --model model.mienmodel
expect "expressions -o = the fit" 1 "is also an input" \
  "$mien" expressions --fit shot.fit.json -o shot.fit.json --model model.mienmodel
expect "model obj -o = the model" 1 "is also an input" "$mien" model obj model.mienmodel -o model.mienmodel
expect "model render -o = the model" 1 "is also an input" \
  "$mien" model render model.mienmodel -o model.mienmodel
expect "track -o = a source frame" 1 "is also an input" \
  "$mien" track 'plates/plate.####.exr' -o plates/plate.0002.exr
expect "track --overlay = the source pattern" 1 "plates/plate.0001.exr: is also an input" \
  "$mien" track 'plates/plate.####.exr' -o t.json --overlay 'plates/plate.%04d.exr'
mkdir -p pts && "$mien" landmarks convert track.json -o 'pts/shot.####.pts' >/dev/null 2>&1
expect ".pts sequence onto itself" 1 "is also an input" \
  "$mien" landmarks convert 'pts/shot.####.pts' --size 360x288 -o 'pts/shot.####.pts'

echo "# 4. stale temporaries"
host=$(hostname | tr -c 'A-Za-z0-9\n' '_')
dead=1
while kill -0 "$dead" 2>/dev/null || [[ -d /proc/$dead ]]; do dead=$((dead + 7919)); done
printf 'x' >"sub/.frame.mien-tmp-$host-$dead-0.json"
printf 'x' >"sub/.frame.mien-tmp-$host-$$-0.json"   # this shell: alive
if "$mien" landmarks convert track.json -o sub/frame.json >/dev/null 2>&1 &&
  [[ ! -e "sub/.frame.mien-tmp-$host-$dead-0.json" && -e "sub/.frame.mien-tmp-$host-$$-0.json" ]]; then
  echo "ok - a dead process's temporary is removed, a live one's kept"
  passed=$((passed + 1))
else
  fail "stale temporaries" "$(ls -a sub)"
fi
rm -rf sub && mkdir sub

echo "# 7. deep JSON nesting"
landmarks_json ",{\"frame\":3,\"extra\":$(nested 100000)}" >deep.json
expect "landmarks nested 100,000 deep" 1 "deeper than 64 levels" "$mien" landmarks convert deep.json -o d.json

echo "# 8. model counts under a valid checksum"
tiny_model 1 1 one-landmark.mienmodel
tiny_model 68 0 no-triangles.mienmodel
expect "model with 1 landmark" 1 "1 landmarks; a model has the 68" "$mien" model obj one-landmark.mienmodel -o m.obj
expect "model without triangles" 1 "the model has no triangles" "$mien" model obj no-triangles.mienmodel -o m.obj
tiny_model 68 1 nan.mienmodel nan
expect "model holding NaN" 1 "mean: holds a NaN or infinite value" "$mien" model obj nan.mienmodel -o m.obj

echo "# 11, 14. unbounded and wrong kinds of input"
ln -s /dev/zero zero.json
expect "/dev/zero as landmarks" 1 "zero.json: is a device" "$mien" landmarks convert zero.json -o z.json
# Sparse (no disk used), and in big/, which snapshots skip rather than checksum 1.1 GB.
mkdir -p big && truncate -s 1100M big/sparse.json
expect "a 1.1 GB landmark file" 1 "sparse.json: is larger than the 1 GiB limit" \
  "$mien" landmarks convert big/sparse.json -o s2.json
rm -r big
mkdir -p dir.json dir.mienmodel
expect "directory as landmarks" 1 "dir.json: is a directory" "$mien" landmarks convert dir.json -o x.json
expect "directory as model" 1 "dir.mienmodel: is a directory" "$mien" model obj dir.mienmodel -o x.obj

echo "# 9. gaps in a track (needs the default model; skipped without it)"
model=${MIEN_CACHE:-${MIEN_CACHE_DEFAULT:-$HOME/.cache/mien}}/models/default.mienmodel
if [[ -f $model ]]; then
  landmarks_json | sed 's/"frame":2,/"frame":100002,/' >gap.json
  expect "fit across a 100,000-frame gap" 1 "gap.json: frame 2: landmarks: frames 2-100001" \
    "$mien" fit --landmarks gap.json --out gap.fit.json --model "$model"
else
  echo "skip - fit across a 100,000-frame gap: no $model"
fi

echo "# 10. integers out of range"
landmarks_json | sed 's/"frame":2,/"frame":18446744073709551615,/' >huge-frame.json
expect "frame 2^64-1" 1 "frames[1].frame: is out of range" "$mien" landmarks convert huge-frame.json -o h.json

echo "# 13. implausible values"
landmarks_json | sed 's/"image_size":\[360,288\]/"image_size":[2000000000,2000000000]/' >huge-size.json
expect "image_size [2e9, 2e9]" 1 "image_size: must be two whole numbers from 1 to 1000000" \
  "$mien" landmarks convert huge-size.json -o hs.json
landmarks_json | sed 's/"image_size":\[360,288\]/"image_size":[1,1]/' >one-pixel.json
expect "image_size [1, 1]" 1 "one-pixel.json: frame 1: frames[0].points[0]: (100.500000, 120.250000) lies more than one frame size outside the 1x1 frame" \
  "$mien" landmarks convert one-pixel.json -o op.json
landmarks_json | sed 's/"frame":2,"points":\[\[100.5,120.25\]/"frame":2,"points":[[1460.5,120.25]/' >far.json
expect "landmarks 1,000 px outside the frame" 1 "far.json: frame 2: frames[1].points[0]: (1460.500000, 120.250000) lies more than one frame size outside the 360x288" \
  "$mien" landmarks convert far.json -o far2.json
expect ".pts of another --size" 1 "pts/shot.0001.pts: frame 1: point 1: (101.000000, 120.750000) lies more than one frame size outside the 36x28 frame of --size" \
  "$mien" landmarks convert 'pts/shot.####.pts' --size 36x28 -o small.json
tiny_model 68 1 tiny.mienmodel   # a valid model: 3 vertices, E = I = 1
fit_json tiny.mienmodel 0.25 >good.fit.json
fit_json tiny.mienmodel 1e308 >huge-beta.fit.json
expect "fit with beta 1e308" 1 "huge-beta.fit.json: frame 2: frames[1].beta[0]: is 1000000 ... beyond the ±1e6" \
  "$mien" expressions --fit huge-beta.fit.json --model tiny.mienmodel
fit_json tiny.mienmodel null >null-beta.fit.json
expect "fit with a non-finite beta (null)" 1 "frames[1].beta[0]: is null (NaN or infinity cannot be stored" \
  "$mien" expressions --fit null-beta.fit.json --model tiny.mienmodel
fit_json tiny.mienmodel 1e400 >inf-beta.fit.json
expect "fit with beta 1e400 (infinite as a double)" 1 "inf-beta.fit.json: not valid JSON" \
  "$mien" expressions --fit inf-beta.fit.json --model tiny.mienmodel
printf '{"schema":"mien.edit","version":1,"ease_frames":2000000000,"edits":[{"type":"magnitude","alpha":0.5}]}\n' >ease.edit.json
expect "edit with ease_frames 2e9" 1 "ease.edit.json: ease_frames: must be 0 to 100000 frames" \
  "$mien" retime --fit good.fit.json --edit ease.edit.json --model tiny.mienmodel -o r.json

echo "# 14. messages name the file the user gave"
mkdir -p huge
huge_exr 100000 100000 huge/plate.0001.exr
expect "EXR with a 100000 x 100000 data window (seq info --pixels)" 1 \
  "huge/plate.0001.exr: the data window, 100000 x 100000 x 1 channels, is larger than the 1073741824 values" \
  "$mien" seq info 'huge/plate.####.exr' --pixels
expect "EXR with a 100000 x 100000 data window (track)" 1 \
  "huge/plate.0001.exr: frame 1: the data window, 100000 x 100000 x 1 channels, is larger" \
  "$mien" track 'huge/plate.####.exr' -o huge.json
mkdir -p dir.fit.json dir.edit.json
expect "directory as landmarks (fit)" 1 "dir.json: is a directory, not a file" \
  "$mien" fit --landmarks dir.json --out d.fit.json --model tiny.mienmodel
expect "directory as fit (expressions)" 1 "dir.fit.json: is a directory, not a file" \
  "$mien" expressions --fit dir.fit.json --model tiny.mienmodel
expect "directory as fit (retime)" 1 "dir.fit.json: is a directory, not a file" \
  "$mien" retime --fit dir.fit.json --alpha 0.5 -o r.json --model tiny.mienmodel
expect "directory as edit file" 1 "dir.edit.json: is a directory, not a file" \
  "$mien" retime --fit good.fit.json --edit dir.edit.json -o r.json --model tiny.mienmodel
expect "directory as model (fit)" 1 "dir.mienmodel: is a directory, not a file" \
  "$mien" fit --landmarks track.json --out d.fit.json --model dir.mienmodel
expect "model render into a missing folder" 1 "no/such/r.png: cannot write: the folder 'no/such' does not exist" \
  "$mien" model render tiny.mienmodel -o no/such/r.png
expect "fit --plot into a missing folder" 1 "no/such/p.png: cannot write: the folder 'no/such' does not exist" \
  "$mien" fit --landmarks track.json --out d.fit.json --plot no/such/p.png --model tiny.mienmodel
expect "track --overlay into a missing folder" 1 "no/such/o.0001.png: cannot write: the folder 'no/such' does not exist" \
  "$mien" track 'plates/plate.####.exr' -o t.json --overlay 'no/such/o.####.png'

echo "# 5. .pts point counts"
mkdir -p pts-count
for count in 4294967364 +68 068 6.8e1; do
  sed "s/^n_points: 68\$/n_points: $count/" pts/shot.0001.pts >pts-count/shot.0001.pts
  expect ".pts with n_points: $count" 1 "pts-count/shot.0001.pts: frame 1: line 2: expected 'n_points: N' with N a whole number from 1 to 100000 in plain digits" \
    "$mien" landmarks convert 'pts-count/shot.####.pts' --size 360x288 -o c.json
done

echo "# 12. numeric flags"
fit=("$mien" fit --landmarks track.json --out o.json --model model.mienmodel)
expect "--iterations -5" 1 "--iterations: '-5' is out of range" "${fit[@]}" --iterations -5
expect "--iterations 4294967297" 1 "--iterations: '4294967297' is out of range" "${fit[@]}" --iterations 4294967297
expect "--sigma nan" 1 "--sigma: 'nan' is not a finite number" "${fit[@]}" --sigma nan
expect "--lambda-identity inf" 1 "--lambda-identity: 'inf' is not a finite number" "${fit[@]}" --lambda-identity inf
expect "--huber-sigmas nan" 1 "--huber-sigmas: 'nan' is not a finite number" "${fit[@]}" --huber-sigmas nan
expect "repeated --sigma" 1 "--sigma: is given more than once" "${fit[@]}" --sigma 1 --sigma 2
expect "--smoothing auto with --lambda-velocity" 1 "--lambda-velocity: cannot be given with --smoothing auto" \
  "${fit[@]}" --smoothing auto --lambda-velocity 10
expect "--lambda-acceleration with --smoothing auto" 1 "--lambda-acceleration: cannot be given with --smoothing auto" \
  "${fit[@]}" --lambda-acceleration 10 --smoothing auto
expect "--method silhouette" 1 "--method: 'silhouette' is not one of joint, per_frame, first_frame_identity" \
  "${fit[@]}" --method silhouette
expect "retime: a paper-only limit with the smooth retime, its value bad too" 1 \
  "--max-jump-seconds: limits the paper's DTW" \
  "$mien" retime --fit good.fit.json --alpha 0.5 --max-jump-seconds abc --model tiny.mienmodel -o r.json
expect "--smoothing fast" 1 "--smoothing: 'fast' is not one of default, auto" "${fit[@]}" --smoothing fast
expect "--smoothing auto with --method per_frame" 1 "--smoothing: auto chooses the joint fit's temporal" \
  "${fit[@]}" --smoothing auto --method per_frame
expect "--size 99999999999x5" 1 "--size (width): '99999999999' is out of range" \
  "$mien" landmarks convert 'pts/shot.####.pts' --size 99999999999x5 -o s.json
expect "render --width 4294967297" 1 "--width: '4294967297' is out of range" \
  "$mien" model render model.mienmodel -o r.png --width 4294967297
expect "render --yaw nan" 1 "--yaw: 'nan' is not a finite number" "$mien" model render model.mienmodel -o r.png --yaw nan
expect "retime --ease 2e9" 1 "--ease: '2000000000' is out of range" \
  "$mien" retime --fit shot.fit.json --alpha 0.5 -o r.json --model model.mienmodel --ease 2000000000
expect "seq info 1-1000000000" 1 "frame 1000000000 is out of range" \
  "$mien" seq info 'plates/plate.####.exr' 1-1000000000

echo "# issue 15. ranges past the last frame; a sequence without a face"
expect "track a range past the last frame" 1 "plates/plate.0004.exr: frame 4: not on disk: 2 of the 5 frames asked for are missing (4-5)" \
  "$mien" track 'plates/plate.####.exr' 1-5 -o t.json
predictor=/usr/share/dlib/shape_predictor_68_face_landmarks.dat
if command -v oiiotool >/dev/null && [[ -f $predictor ]]; then
  mkdir -p grey
  oiiotool --frames 1-3 --pattern constant:color=0.18,0.18,0.18,1 96x64 4 -d half \
    -o 'grey/grey.#.exr' >/dev/null 2>&1
  expect "track a sequence without a face" 1 "no face found in any of the 3 frames (1-3)" \
    "$mien" track 'grey/grey.####.exr' -o grey.json
else
  echo "skip - track a sequence without a face: no oiiotool or no $predictor"
fi

# A face below the predictor's size: franck's frames shrunk to a third (a 43 px face) track,
# with a warning saying the points are coarse.
franck=${MIEN_CACHE:-${MIEN_CACHE_DEFAULT:-$HOME/.cache/mien}}/footage/franck/franck.0001.exr
if command -v oiiotool >/dev/null && [[ -f $predictor && -f $franck ]]; then
  mkdir -p small
  for f in 1 2; do oiiotool "$franck" --resize 120x96 -o "small/small.000$f.exr" >/dev/null 2>&1; done
  output=$("$mien" track 'small/small.####.exr' -o small.json 2>&1)
  if [[ $? == 0 && $output == *"warning: the face is 4"*"px wide"* && -f small.json ]]; then
    echo "ok - a small face is tracked with a warning"
    passed=$((passed + 1))
  else
    fail "a small face is tracked with a warning" "$output"
  fi
  rm -rf small small.json
fi
if command -v ffprobe >/dev/null; then
  expect "seq convert a clip that is not there" 1 "no-such.mp4: ffprobe cannot read this clip" \
    "$mien" seq convert no-such.mp4 -o 'clip/clip.####.exr'
  expect "seq convert a text file" 1 "track.json: ffprobe cannot read this clip" \
    "$mien" seq convert track.json -o 'clip/clip.####.exr'
fi

# mien edit reads the flow's and the blend's flags before it starts: nothing is tracked,
# nothing written (left to the blend stage, the refusal came after track, fit, retime, flow).
expect "edit with a blend flag out of range" 1 "--grid: '0' is out of range" \
  "$mien" edit 'plates/plate.####.exr' 1-3 -o 'edited/e.####.exr' --alpha 0.5 --grid 0
expect "edit with an unknown DIS preset" 1 "--dis: 'slow' is not one of ultrafast, fast, medium" \
  "$mien" edit 'plates/plate.####.exr' 1-3 -o 'edited/e.####.exr' --alpha 0.5 --dis slow

# mien edit checks its output against its source before it starts (#27, item 14): no stage
# runs, no work folder is made.
expect "edit -o = the source pattern" 1 "plates/plate.0001.exr: is also an input" \
  "$mien" edit 'plates/plate.####.exr' 1-3 -o 'plates/plate.####.exr' --alpha 0.5
expect "edit -o = the source, spelt another way" 1 "is the same file as the input 'plates/plate.0001.exr'" \
  "$mien" edit 'plates/plate.####.exr' 1-3 -o './plates/../plates/plate.%04d.exr' --alpha 0.5

# Every file of the edit's work folder is checked before any stage runs (#27, item 14): a
# before_after.mp4 that is a folder failed only after track, fit, retime, flow and blend.
mkdir -p w/before_after.mp4
expect "edit with a before_after.mp4 that is a folder" 1 "w/before_after.mp4: is a directory ... regular files only" \
  "$mien" edit 'plates/plate.####.exr' 1-3 -o 'edited/e.####.exr' --alpha 0.5 --work w
rmdir w/before_after.mp4 w

# One run at a time into a work folder and into an output pattern (#27, item 3): with the
# lock held (here by flock(1), as a running edit or blend holds it), a second run is refused
# before any work, naming the folder or the pattern; nothing is written. (mien blend takes
# its lock once its inputs are checked: edit_graph_test runs it on real frames.)
mkdir -p w/flow edited
: >w/.mien-edit.mien-lock
: >edited/.e.####.exr.mien-lock
expect "edit into a work folder in use" 1 "w: is in use by another run ... wait for it to end" \
  flock w/.mien-edit.mien-lock "$mien" edit 'plates/plate.####.exr' 1-3 -o 'edited/e.####.exr' --alpha 0.5 --work w
expect "edit into an output pattern in use" 1 "edited/e.####.exr: is in use by another run" \
  flock edited/.e.####.exr.mien-lock "$mien" edit 'plates/plate.####.exr' 1-3 -o 'edited/e.####.exr' --alpha 0.5 --work w
rm -rf w edited

# A file name that is not UTF-8 (Latin-1 bytes) cannot be recorded in a JSON sidecar: refused
# before any work (#27, item 13), the bytes shown escaped. The whole fit ran first, then
# failed writing its sidecar ("invalid UTF-8 byte"), naming no file.
landmarks_json >$'lm\xff\xfe.json'
expect "fit of a track with a Latin-1 name" 2 "argument 3 ('lm\\xff\\xfe.json') is not UTF-8 text ... rename the file" \
  "$mien" fit --landmarks $'lm\xff\xfe.json' --out fit.json --quiet
expect "retime into a Latin-1 name" 2 "('r\\xe9.json') is not UTF-8 text" \
  "$mien" retime --fit fit.json --alpha 0.5 -o $'r\xe9.json'
rm -f $'lm\xff\xfe.json'

echo "# $passed passed, $failures failed"
((failures == 0))
