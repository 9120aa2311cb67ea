#!/bin/sh
# readme_tour.sh CTL SOURCE_DIR WORK_DIR: runs every `./build/ctl …` line of the README,
# in order, in a scratch folder that sees the source tree's examples/ and stdlib/, so the
# tour a newcomer types keeps working, and checks the headline snippet. Exit 0 = pass.
set -u
ctl=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work/build" "$work/out" && cd "$work" || exit 1
ln -s "$src/examples" examples && ln -s "$src/stdlib" stdlib && ln -s "$ctl" build/ctl || exit 1
n=0
grep '^\./build/ctl ' "$src/README.md" | sed 's/[[:space:]]*#.*$//' > tour.txt
while IFS= read -r line; do
  n=$((n + 1))
  sh -c "$line" >out.txt 2>&1 || { cat out.txt >&2; echo "FAIL: README tour line: $line" >&2; exit 1; }
done < tour.txt
[ "$n" -gt 0 ] || { echo "FAIL: no ./build/ctl lines in the README" >&2; exit 1; }
# The headline snippet (the README's first ```ctl block) checks as printed, warnings included.
awk '/^```ctl$/ { inside = 1; next } /^```$/ { if (inside) exit } inside' "$src/README.md" > headline.ctl
[ -s headline.ctl ] || { echo "FAIL: no \`\`\`ctl block in the README" >&2; exit 1; }
"$ctl" check --Werror headline.ctl || { echo "FAIL: the README's headline snippet does not check" >&2; exit 1; }
echo "README tour: $n commands ran"
