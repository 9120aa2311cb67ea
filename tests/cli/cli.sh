#!/bin/bash
# cli.sh CASE CTL SOURCE_DIR WORK_DIR: one end-to-end case of the command-line convention
# (docs/ctl.1, README "Commands"); exit 0 = pass, 77 = skipped, anything else = fail.
set -u
case_name=$1 ctl=$2 src=$3 work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
cp "$src/tests/cli/tiny.ctl" tiny.ctl

fail() { echo "FAIL: $*" >&2; exit 1; }
expect_status() {  # expect_status N command…: runs it, stdout+stderr in out.txt
  want=$1; shift
  "$@" >out.txt 2>&1
  got=$?
  [ "$got" -eq "$want" ] || { cat out.txt >&2; fail "exit status $got, expected $want: $*"; }
}
expect_text() { grep -qF -- "$1" out.txt || { cat out.txt >&2; fail "no '$1' in the output"; }; }
expect_no_text() { ! grep -qF -- "$1" out.txt || { cat out.txt >&2; fail "'$1' in the output"; }; }
commands() { "$ctl" help | sed -n '/^Commands:/,/^$/p' | awk 'NF>1 {print $1}'; }

case $case_name in
  help)
    expect_status 0 "$ctl"
    expect_text "Commands:"
    for c in check fmt compile plot status info render plan storyboard video pencil catalogue help; do
      expect_text "  $c "
    done
    expect_status 0 "$ctl" help
    expect_text "Commands:"
    [ "$(commands | wc -l)" -ge 13 ] || fail "the command list is short"
    # Every command's help ends with examples, each a ctl command line.
    for c in $(commands); do
      expect_status 0 "$ctl" help "$c"
      "$ctl" "$c" --help >help2.txt 2>&1 || fail "ctl $c --help"
      cmp -s out.txt help2.txt || fail "'ctl help $c' and 'ctl $c --help' differ"
      n=$(sed -n '/^Examples:/,$p' out.txt | grep -c '^  ctl ')
      [ "$n" -ge 1 ] || { cat out.txt >&2; fail "'ctl help $c' ends with no examples"; }
      [ "$(tail -1 out.txt | cut -c1-6)" = "  ctl " ] || fail "'ctl help $c' does not end with an example"
    done
    # The script statements, from the forms themselves (docs/language.md §12 is checked the same way).
    expect_status 0 "$ctl" help forms
    expect_text "At the top level:"
    expect_text "  lens ANGLE"
    expect_text "In a path block:"
    expect_status 2 "$ctl" help rendr
    expect_text "ctl help: error: unknown command 'rendr' (did you mean 'render'?)"
    ;;
  man)
    # docs/ctl.1 is what `ctl help --man` prints; refresh with CTL_UPDATE_GOLDEN=1.
    "$ctl" help --man >ctl.1 || fail "ctl help --man"
    if [ -n "${CTL_UPDATE_GOLDEN:-}" ]; then cp ctl.1 "$src/docs/ctl.1"; fi
    diff -u "$src/docs/ctl.1" ctl.1 || fail "docs/ctl.1 is out of date: run with CTL_UPDATE_GOLDEN=1"
    for c in $(commands); do grep -q "^\.SS $c\$" ctl.1 || fail "the man page lacks '$c'"; done
    grep -qF 'skip\-existing' ctl.1 || fail "the man page lacks render's options"
    grep -q '^ctl render examples/procession.ctl' ctl.1 || fail "the man page lacks the examples"
    if command -v man >/dev/null; then
      MANWIDTH=80 man -l ctl.1 >man.txt 2>man.err || { cat man.err >&2; fail "man cannot read it"; }
      grep -q "Ray trace (or wire-frame) frames" man.txt || fail "man shows no render"
      ! grep -q "warning" man.err || { cat man.err >&2; fail "man warns"; }
    fi
    ;;
  completion)
    "$ctl" help --bash-completion >ctl.bash || fail "ctl help --bash-completion"
    complete_words() {  # complete_words WORD…: what bash completes the last word to
      bash -c '. ./ctl.bash; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _ctl; printf "%s\n" "${COMPREPLY[@]}"' _ "$@"
    }
    complete_words ctl ren | grep -qx render || fail "'ctl ren' does not complete to render"
    complete_words ctl render --sk | grep -qx -- --skip-existing || fail "no --skip-existing"
    complete_words ctl storyboard --fr | grep -qx -- --frames || fail "no storyboard --frames"
    complete_words ctl check tin | grep -qx tiny.ctl || fail "files are not completed"
    ;;
  exit_codes)
    # A missing input exits 3 with the OS's reason, whatever the command.
    for args in "check" "fmt" "compile" "info" "status --object a --frame 1" \
        "plot --object a -o p.svg" "plan -o p.png" "pencil --camera c -o p.####.png" \
        "render -o f.####.png"; do
      set -- $args
      cmd=$1; shift
      expect_status 3 "$ctl" "$cmd" missing.ctl "$@"
      expect_text "ctl $cmd: error: cannot read 'missing.ctl': No such file or directory"
    done
    # The command-line library's own messages, in the same form, with a pointer to --help.
    expect_status 2 "$ctl" render tiny.ctl --frobnicate
    expect_text "ctl render: error: The following argument was not expected: --frobnicate"
    expect_text "Run 'ctl render --help' for usage."
    expect_status 2 "$ctl" plot tiny.ctl -o p.svg
    expect_text "ctl plot: error: --object is required"
    expect_text "Run 'ctl plot --help' for usage."
    expect_status 2 "$ctl" frob
    expect_text "ctl: error: unknown command 'frob'"
    ;;
  stdin)
    expect_status 0 "$ctl" check - <tiny.ctl
    expect_text "<stdin>:23:19: warning: shot 'd' (3..6) overlaps"
    "$ctl" compile tiny.ctl -o file.table 2>/dev/null || fail "compile"
    "$ctl" compile - <tiny.ctl >stdin.table 2>/dev/null || fail "compile -"
    cmp -s file.table stdin.table || fail "compile - differs from compiling the file"
    expect_status 0 "$ctl" info - <tiny.ctl
    expect_text "Frames: 1..6"
    expect_status 0 "$ctl" status - --object a --frame 3 <tiny.ctl
    expect_text "Pos:      (-1.000, 0.500, 0.000)"
    printf 'scene "s" {start 1;end 2}\n' | "$ctl" fmt - >fmt.out 2>&1 || fail "fmt -"
    [ "$(cat fmt.out)" = 'scene "s" { start 1; end 2 }' ] || { cat fmt.out >&2; fail "fmt - output"; }
    printf 'scene "s" {start 1;end 2}\n' >messy.ctl
    expect_status 1 "$ctl" fmt --check - <messy.ctl
    expect_text "<stdin>: not formatted"
    ;;
  image_codec)
    # OpenImageIO is a module loaded on the first image other than a PNG (runtime/image/codec.h):
    # a command that reads and writes no such image does not load its libraries; PNG frames,
    # wire frames and PNG textures go through libpng (png_codec.h); an EXR or TIFF render
    # loads the module.
    LD_DEBUG=files "$ctl" check --quiet tiny.ctl >out.txt 2>&1 || { cat out.txt >&2; fail "check"; }
    expect_no_text "libOpenImageIO"
    expect_no_text "ctl_codec_oiio"
    LD_DEBUG=files "$ctl" compile --quiet tiny.ctl -o tiny.table >out.txt 2>&1 ||
      { cat out.txt >&2; fail "compile"; }
    expect_no_text "libOpenImageIO"
    LD_DEBUG=files "$ctl" render --quiet --frames 1 --width 16 tiny.ctl -o f.png >out.txt 2>&1 ||
      { cat out.txt >&2; fail "render"; }
    expect_no_text "ctl_codec_oiio"
    expect_no_text "libOpenImageIO"
    expect_text "libpng16"
    [ -s f.png ] || fail "no frame"
    LD_DEBUG=files "$ctl" render --quiet --renderer wire --frames 1 --width 16 tiny.ctl -o w.png \
      >out.txt 2>&1 || { cat out.txt >&2; fail "wire render"; }
    expect_no_text "ctl_codec_oiio"
    [ -s w.png ] || fail "no wire frame"
    LD_DEBUG=files "$ctl" render --quiet --frames 1 --width 16 \
      "$src/tests/images/scenes/texture.ctl" -o t.png \
      >out.txt 2>&1 || { cat out.txt >&2; fail "texture render"; }
    expect_no_text "ctl_codec_oiio"
    [ -s t.png ] || fail "no textured frame"
    for format in exr tif; do
      LD_DEBUG=files "$ctl" render --quiet --frames 1 --width 16 tiny.ctl -o "f.$format" \
        >out.txt 2>&1 || { cat out.txt >&2; fail "$format render"; }
      expect_text "ctl_codec_oiio.so"
      expect_text "libOpenImageIO"
      [ -s "f.$format" ] || fail "no $format frame"
    done
    ;;
  adaptive)
    # --adaptive [T]: bare (0.3), with a threshold, and 0 (every pixel refined: the same
    # file as without it); a bad threshold is a usage error.
    expect_status 0 "$ctl" render --quiet --frames 3 --width 48 --samples 4 tiny.ctl -o full.png
    expect_status 0 "$ctl" render --quiet --frames 3 --width 48 --samples 4 --adaptive 0 tiny.ctl -o zero.png
    cmp -s full.png zero.png || fail "--adaptive 0 is not the full supersampling"
    expect_status 0 "$ctl" render --quiet --frames 3 --width 48 --samples 4 --adaptive tiny.ctl -o bare.png
    expect_status 0 "$ctl" render --quiet --frames 3 --width 48 --samples 4 --adaptive=0.1 tiny.ctl -o low.png
    [ -s bare.png ] && [ -s low.png ] || fail "--adaptive wrote no frame"
    expect_status 2 "$ctl" render --frames 3 --samples 4 tiny.ctl --adaptive 5 -o bad.png
    expect_text "--adaptive: '5' is not a threshold from 0 to 3"
    expect_status 2 "$ctl" render --frames 3 --samples 4 tiny.ctl --adaptive=x -o bad.png
    expect_text "--adaptive: 'x' is not a threshold"
    [ ! -e bad.png ] || fail "a usage error wrote a frame"
    ;;
  outside_project)
    # Issue 17: a script's render output is relative to the script and stays in its folder.
    mkdir -p proj/shots elsewhere
    cp tiny.ctl proj/shots/in.ctl
    { cat proj/shots/in.ctl; echo 'render { output "out/f.####.png" }'; } >proj/shots/own.ctl
    expect_status 0 "$ctl" render --quiet --frames 1 proj/shots/own.ctl
    [ -s proj/shots/out/f.0001.png ] || fail "the script's output is not beside the script"
    [ ! -e out ] || fail "the script's output went to the current folder"
    for escape in '../../elsewhere/f.####.png' "$PWD/elsewhere/f.####.png"; do
      { cat proj/shots/in.ctl; echo "render { output \"$escape\" }"; } >proj/shots/escape.ctl
      expect_status 1 "$ctl" render --frames 1 proj/shots/escape.ctl
      expect_text "error: proj/shots/escape.ctl: the script's render output '$escape' is outside the script's folder 'proj/shots'"
      expect_text "--allow-outside"
      [ -z "$(ls -A elsewhere)" ] || fail "an escaping output wrote $(ls -A elsewhere)"
    done
    ln -s ../../elsewhere proj/shots/link
    { cat proj/shots/in.ctl; echo 'render { output "link/f.####.png" }'; } >proj/shots/link.ctl
    expect_status 1 "$ctl" render --frames 1 proj/shots/link.ctl
    expect_text "is outside the script's folder"
    expect_status 0 "$ctl" render --quiet --frames 1 --allow-outside proj/shots/escape.ctl
    [ -s elsewhere/f.0001.png ] || fail "--allow-outside did not write where the script says"
    rm elsewhere/f.0001.png
    expect_status 0 "$ctl" render --quiet --frames 1 proj/shots/escape.ctl -o elsewhere/g.####.png
    [ -s elsewhere/g.0001.png ] || fail "-o is the user's choice and is not checked"
    expect_status 1 "$ctl" farm script proj/shots/escape.ctl
    expect_text "is outside the script's folder"
    ;;
  verbosity)
    expect_status 0 "$ctl" check tiny.ctl
    expect_text "warning: shot 'd'"
    expect_status 0 "$ctl" check --quiet tiny.ctl
    [ ! -s out.txt ] || { cat out.txt >&2; fail "--quiet printed something"; }
    expect_status 1 "$ctl" check --quiet --Werror tiny.ctl  # an error still shows
    expect_text "error: shot 'd'"
    expect_status 0 "$ctl" render --quiet tiny.ctl --frames 1-2 -o q/f.####.png
    [ ! -s out.txt ] || { cat out.txt >&2; fail "render --quiet printed something"; }
    [ -s q/f.0002.png ] || fail "render --quiet wrote no frames"
    expect_status 0 "$ctl" render tiny.ctl --frames 1-3 -o r/f.####.png
    expect_text "(1/3, about"   # the time left
    expect_text "ctl render: 3 frames rendered"
    expect_status 0 "$ctl" compile --verbose tiny.ctl -o v.table
    expect_text "ctl compile: wrote 'v.table'"
    ;;
  color)
    esc=$(printf '\033')
    expect_status 0 "$ctl" check tiny.ctl           # piped: plain
    expect_no_text "$esc["
    expect_status 0 "$ctl" check --color always tiny.ctl
    expect_text "$esc[1;35mwarning"
    expect_status 0 env NO_COLOR=1 "$ctl" check --color always tiny.ctl  # asked for: coloured
    expect_text "$esc["
    command -v script >/dev/null || { echo "no script(1) for a terminal: the rest skipped"; exit 0; }
    # On a terminal (script(1) gives one): coloured, unless NO_COLOR is set.
    script -qec "'$ctl' check tiny.ctl" /dev/null >out.txt 2>&1
    expect_text "$esc[1;35mwarning"
    script -qec "env NO_COLOR=1 '$ctl' check tiny.ctl" /dev/null >out.txt 2>&1
    expect_text "warning"
    expect_no_text "$esc["
    ;;
  compile_output)
    expect_status 0 "$ctl" compile tiny.ctl
    [ -s tiny.table ] || fail "ctl compile FILE wrote no FILE.table beside it"
    [ ! -s out.txt ] || ! grep -q "ctl-table" out.txt || fail "the table went to the terminal"
    head -c 10 tiny.table | grep -q "ctl-table" || fail "tiny.table is not a table"
    mkdir -p sub && cp tiny.ctl sub/
    expect_status 0 "$ctl" compile sub/tiny.ctl
    [ -s sub/tiny.table ] || fail "not beside the script"
    "$ctl" compile tiny.ctl -o - >stdout.table 2>/dev/null || fail "compile -o -"
    cmp -s tiny.table stdout.table || fail "-o - differs from the file"
    ;;
  frames)
    # One frame-list syntax on every --frames: N, A-B, A..B, A-BxS and lists.
    expect_status 0 "$ctl" render tiny.ctl --frames 1..5x2 --renderer wire -o w/f.%04d.png
    [ -f w/f.0001.png ] && [ -f w/f.0003.png ] && [ -f w/f.0005.png ] && [ ! -e w/f.0002.png ] ||
      { ls w >&2; fail "render --frames 1..5x2 with a %04d pattern"; }
    expect_status 0 "$ctl" storyboard "w/f.####.png" --frames 1-5x2 -o sheet.png
    [ -s sheet.png ] || fail "storyboard --frames with a step"
    expect_status 0 "$ctl" storyboard "w/f.%04d.png" --frames 1,3 -o sheet2.png
    expect_status 0 "$ctl" video "w/f.####.png" --frames 1-5x2 -o v.gif
    [ -s v.gif ] || fail "video --frames with a step"
    expect_status 0 "$ctl" plot tiny.ctl --object a --frames 1-6x2 -o p.svg
    [ -s p.svg ] || fail "plot --frames with a step"
    expect_status 0 "$ctl" plan tiny.ctl --frames 1..6x3 -o plan.png
    [ -s plan.png ] || fail "plan --frames with a step"
    expect_status 0 "$ctl" pencil tiny.ctl --camera c --cast a --frames 2-6x2 -o pen/p.####.png
    [ -f pen/p.0002.png ] && [ -f pen/p.0004.png ] && [ -f pen/p.0006.png ] && [ ! -e pen/p.0003.png ] ||
      { ls pen >&2; fail "pencil --frames 2-6x2"; }
    for c in "render tiny.ctl -o x/f.####.png" "storyboard w/f.####.png -o s.png" \
        "video w/f.####.png -o v2.gif" "plot tiny.ctl --object a -o p2.svg" "plan tiny.ctl -o p2.png" \
        "pencil tiny.ctl --camera c -o pp/p.####.png"; do
      expect_status 2 "$ctl" $c --frames 1-x
      expect_text "bad frame list '1-x'"
      expect_text "FIRST..LAST"
    done
    expect_status 2 "$ctl" render tiny.ctl --frames 1-6 -o still.png
    expect_text "write #### or %04d for the frame number"
    ;;
  width)
    # The script's width limits (8 to 16384 pixels) are every command's.
    for c in "render tiny.ctl -o f.####.png" "pencil tiny.ctl --camera c -o p.####.png"; do
      expect_status 2 "$ctl" $c --width 7
      expect_text "8"
      expect_status 2 "$ctl" $c --width 16385
      expect_text "16384"
    done
    expect_status 0 "$ctl" render tiny.ctl --frames 1 --width 8 -o w8.####.png
    [ -s w8.0001.png ] || fail "--width 8 rendered nothing"
    # Issue 17: a tall field made a frame of 16384×16384000 pixels and std::bad_alloc.
    sed 's/width 32; set yard/width 16384; field 1000:1; set yard/' tiny.ctl >tall.ctl
    expect_status 1 "$ctl" render tall.ctl --frames 1 -o tall.####.png
    expect_text "error: a frame would be 16384×16384000 pixels (width 16384, field 1000:1), more than 268435456 pixels"
    [ ! -e tall.0001.png ] || fail "a frame past the pixel limit was written"
    sed 's/width 32/width 7/' tiny.ctl >narrow.ctl
    expect_status 1 "$ctl" check narrow.ctl
    expect_text "between 8 and 16384"
    ;;
  *) fail "unknown case $case_name" ;;
esac
echo "ok: $case_name"
