#!/bin/bash
# install.sh BUILD_DIR SOURCE_DIR WORK_DIR: `cmake --install` into a temporary prefix, then the
# installed ctl runs an example from another folder, finding its stdlib beside itself.
set -u
build=$1 src=$2 work=$3
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work/project" || exit 1
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >"$work/install.log" 2>&1 ||
  { cat "$work/install.log" >&2; fail "cmake --install"; }
[ -x "$prefix/bin/ctl" ] || fail "no bin/ctl"
[ -f "$prefix/lib/ctl/ctl_codec_oiio.so" ] || fail "no lib/ctl/ctl_codec_oiio.so (the image codec)"
[ -f "$prefix/share/ctl/stdlib/cast/robot.ctl" ] || fail "no share/ctl/stdlib"
[ -f "$prefix/share/man/man1/ctl.1" ] || fail "no man page"
[ -f "$prefix/share/bash-completion/completions/ctl" ] || fail "no bash completion"
# A file only the installed stdlib has: the installed ctl must find that stdlib, not the source tree's.
printf 'material installed_marker { color (1, 0, 1) }\n' >"$prefix/share/ctl/stdlib/installed_marker.ctl"
cp "$src/examples/procession.ctl" "$work/project/"
printf 'import "stdlib/installed_marker.ctl"\n' >>"$work/project/procession.ctl"
cd "$work/project" || exit 1
unset CTL_STDLIB
"$prefix/bin/ctl" check --Werror procession.ctl || fail "the installed ctl cannot check an example"
"$prefix/bin/ctl" compile procession.ctl || fail "the installed ctl cannot compile it"
[ -s procession.table ] || fail "no table"
"$prefix/bin/ctl" render procession.ctl --frames 1 --width 32 -o "out/f.####.png" >/dev/null 2>&1 ||
  fail "the installed ctl cannot render it"
[ -s out/f.0001.png ] || fail "no frame"
# CTL_STDLIB still overrides.
CTL_STDLIB=$work/nowhere "$prefix/bin/ctl" check procession.ctl >err.txt 2>&1 &&
  fail "CTL_STDLIB was not used"
grep -q "cannot find 'stdlib/" err.txt || { cat err.txt >&2; fail "CTL_STDLIB: no 'cannot find'"; }
echo "ok: installed to $prefix and ran from $work/project"
