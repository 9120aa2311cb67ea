#!/bin/sh
# seeing.sh CASE CTL SOURCE_DIR WORK_DIR OIIOTOOL: one end-to-end case; exit 0 = pass,
# 77 = skipped (no oiiotool), anything else = fail with a message.
set -u
case_name=$1 ctl=$2 src=$3 work=$4 oiiotool=${5:-}
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1

fail() { echo "FAIL: $*" >&2; exit 1; }
need_oiiotool() { [ -n "$oiiotool" ] || { echo "no oiiotool: skipped"; exit 77; }; }
# Three 32x24 frames (one picture, copied) as frame.0001.png ... frame.0003.png; frame 2
# left out when $1 is 'gap'.
make_frames() {
  need_oiiotool
  "$oiiotool" --pattern fill:top=1,0,0:bottom=0,0,1 32x24 3 -d uint8 -o frame.0001.png ||
    fail "oiiotool"
  [ "${1:-}" = gap ] || cp frame.0001.png frame.0002.png
  cp frame.0001.png frame.0003.png
}
expect_status() {  # expect_status N command…: runs it, output in out.txt
  want=$1; shift
  "$@" >out.txt 2>&1
  got=$?
  [ "$got" -eq "$want" ] || { cat out.txt >&2; fail "exit status $got, expected $want: $*"; }
}
expect_text() { grep -q -- "$1" out.txt || { cat out.txt >&2; fail "no '$1' in the output"; }; }

case $case_name in
  plan)
    expect_status 0 "$ctl" plan "$src/examples/procession.ctl" --width 256 --label-every 30 -o plan.png
    [ -s plan.png ] || fail "no plan.png"
    expect_status 0 "$ctl" plan "$src/examples/inspection.ctl" --frames 1-40 --view set -o set.png
    [ -s set.png ] || fail "no set.png"
    ;;
  plan_usage)
    expect_status 2 "$ctl" plan "$src/examples/procession.ctl" --frames 9-x -o plan.png
    expect_text "bad frame list '9-x'"
    expect_status 2 "$ctl" plan "$src/examples/procession.ctl" --width 10 -o plan.png
    [ ! -e plan.png ] || fail "a plan was written after a usage error"
    ;;
  storyboard)
    make_frames gap
    expect_status 0 "$ctl" storyboard "frame.####.png" --frames 1-3 --columns 2 -o sheet.png
    expect_text "frame 2: cannot read"
    [ -s sheet.png ] || fail "no sheet.png"
    expect_status 0 "$ctl" storyboard "frame.####.png" -o found.png
    expect_status 0 "$ctl" storyboard "frame.####.png" -o new/folder/sheet.png
    [ -s new/folder/sheet.png ] || fail "no sheet in a new folder"
    expect_status 3 "$ctl" storyboard "none.####.png" -o none.png
    expect_text "no files match"
    expect_status 2 "$ctl" storyboard "frame.png" -o x.png
    ;;
  video_gif)
    make_frames gap
    expect_status 0 "$ctl" video "frame.####.png" --fps 25 --twos --loop -o anim.gif
    # Frames 1..3, frame 2 missing (frame 1 held in its place), each twice: 6 pictures.
    expect_text "6 pictures of 2 frames (1-3), 0.24 s at 25 fps, looping"
    "$oiiotool" --info anim.gif >info.txt 2>&1 || fail "oiiotool cannot read anim.gif"
    grep -q "6 subimages" info.txt || { cat info.txt >&2; fail "not 6 subimages"; }
    expect_status 0 "$ctl" video "frame.####.png" --reverse --hold 3=5 -o back.gif
    expect_text "7 pictures"
    expect_status 0 "$ctl" video "frame.####.png" -o new/folder/anim.gif
    [ -s new/folder/anim.gif ] || fail "no GIF in a new folder"
    expect_status 2 "$ctl" video "frame.####.png" -o anim.avi
    expect_status 2 "$ctl" video "frame.####.png" --hold 3 -o anim.gif
    ;;
  video_mp4_without_ffmpeg)
    make_frames
    expect_status 4 env PATH=/nonexistent "$ctl" video "frame.####.png" -o anim.mp4
    expect_text "needs ffmpeg"
    [ ! -e anim.mp4 ] || fail "an mp4 was left behind"
    ;;
  pencil)
    expect_status 0 "$ctl" pencil "$src/examples/procession.ctl" --camera main --cast chief \
      --frames 1-24 --every 8 --width 64 -o "out/pencil.####.png"
    expect_text "3 pencil frames written (1-24 every 8)"
    for f in 0001 0009 0017; do [ -s "out/pencil.$f.png" ] || fail "no pencil frame $f"; done
    [ "$(ls out | wc -l)" -eq 3 ] || fail "pencil wrote frames it should have skipped"
    # The set alone, through the other camera of a two-camera scene.
    expect_status 0 "$ctl" pencil "$src/examples/hit-the-show/room.ctl" --camera close \
      --frames 1-2 --width 64 -o "set/p.####.png"
    [ -s set/p.0002.png ] || fail "no set-only pencil frame"
    ;;
  render_wire)
    expect_status 0 "$ctl" render "$src/examples/procession.ctl" --renderer wire --width 64 \
      --frames 1-30x10 -o "w/f.####.png"
    expect_text "3 frames rendered, 0 skipped"
    expect_status 0 "$ctl" render "$src/examples/procession.ctl" --renderer wire --width 64 \
      --frames 1-30x10 --skip-existing -o "w/f.####.png"
    expect_text "0 frames rendered, 3 skipped"
    # The renderer is in each frame's hash: the tracer re-renders them.
    expect_status 0 "$ctl" render "$src/examples/procession.ctl" --width 32 \
      --frames 1-30x10 --skip-existing -o "w/f.####.png"
    expect_text "3 frames rendered, 0 skipped"
    expect_status 2 "$ctl" render "$src/examples/procession.ctl" --renderer pencil -o "x.png"
    ;;
  plan_underlay)
    expect_status 0 "$ctl" plan "$src/examples/inspection.ctl" --underlay ray --width 128 -o ray.png
    [ -s ray.png ] || fail "no ray.png"
    "$ctl" compile "$src/examples/inspection.ctl" -o t.table >/dev/null 2>&1 || fail "compile"
    expect_status 0 "$ctl" plan t.table --width 128 -o table.png
    expect_text "holds no tracks"
    [ -s table.png ] || fail "no table.png"
    ;;
  pencil_usage)
    expect_status 2 "$ctl" pencil "$src/examples/procession.ctl" --camera chief -o "p.####.png"
    expect_text "no such camera"
    expect_status 2 "$ctl" pencil "$src/examples/procession.ctl" --camera main --cast nobody \
      -o "p.####.png"
    expect_text "cast: chief, blue, green, rusher, purple, white"
    expect_status 2 "$ctl" pencil "$src/examples/procession.ctl" --camera main -o "p.png"
    expect_status 2 "$ctl" pencil "$src/examples/procession.ctl" --camera main --frames 80-200 \
      -o "p.####.png"
    ;;
  *) fail "unknown case $case_name" ;;
esac
exit 0
