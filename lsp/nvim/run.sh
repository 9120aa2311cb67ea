#!/bin/sh
# The Neovim test of `ctl lsp` (ctest LspNeovim): headless Neovim's own LSP client drives
# the server through drive.lua on a copy of an example; each expected result is checked.
# Usage: run.sh CTL SOURCE_DIR. Skipped (exit 77) when nvim is not installed.
set -u
ctl=$1 src=$2
if ! command -v nvim >/dev/null 2>&1; then
  echo "skipped: nvim is not installed (scripts/setup installs Debian's neovim)"
  exit 77
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp "$src/examples/fig3_4_motion_segments.ctl" "$tmp/scene.ctl"
# Neovim's state, cache and LSP log stay in the scratch folder.
XDG_CONFIG_HOME=$tmp/config XDG_DATA_HOME=$tmp/data XDG_STATE_HOME=$tmp/state \
XDG_CACHE_HOME=$tmp/cache CTL=$ctl CTL_SCRIPT=$tmp/scene.ctl CTL_RESULT=$tmp/result.txt \
  timeout 120 nvim --headless -u NONE -i NONE -n -c "luafile $src/lsp/nvim/drive.lua" \
  </dev/null >"$tmp/nvim.out" 2>&1
status=$?
if [ ! -f "$tmp/result.txt" ]; then
  echo "FAIL: nvim wrote no results (exit $status)"
  cat "$tmp/nvim.out"
  exit 1
fi
failed=0
for want in \
  "started=true" \
  "opened=true" \
  "clean=0" \
  "diagnosed=true" \
  "diagnostic=16:14:unknown-name:unknown model 'robt'; did you mean 'robot'?" \
  "fixed=true" \
  "hover_track=true" \
  "hover_segment=method: trigonometric " \
  "definition=stdlib/cast/robot.ctl:" \
  "formatted=true" \
  "stopped=true"; do
  if ! grep -qF -- "$want" "$tmp/result.txt"; then
    echo "FAIL: expected '$want'"
    failed=1
  fi
done
if [ $failed -ne 0 ] || grep -q '^error=' "$tmp/result.txt"; then
  echo "--- results"; cat "$tmp/result.txt"
  echo "--- nvim"; cat "$tmp/nvim.out"
  exit 1
fi
echo "ok: $(wc -l < "$tmp/result.txt") results as expected"
