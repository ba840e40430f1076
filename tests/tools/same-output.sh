#!/usr/bin/env bash
# Runs a fixed list of boomsim commands with two binaries and compares their standard output,
# standard error, exit status and the files they write, byte for byte (timings aside: lines
# with "ms" or "flights in" are left out). For refactors that must not change a result:
#
#   tests/tools/same-output.sh OLD_BINARY NEW_BINARY
#
# Prints one line a command (same / DIFFERS) and, last, a fingerprint of everything the new
# binary printed and wrote (sha256 over the outputs in order), so a later run can show that
# nothing moved. Exits 1 when any command differs.
set -u
old=$(realpath "$1"); new=$(realpath "$2")
here=$(cd "$(dirname "$0")/../.." && pwd)
commands=(
  "simulate"
  "simulate --design tri3"
  "simulate --design hex6 --preset fine"
  "simulate --format json"
  "simulate --format csv --design tri3"
  "simulate --inflow momentum --design hex6"
  "simulate --integrator rk4 --spin 15 --layover 30"
  "simulate --tune dingle.twist=1.5 --tune all.dihedral=1"
  "simulate --design $here/designs/classic2d-plan.toml --tune elbow=110"
  "simulate --scatter --throws 40"
  "simulate --wind 3 --wind-angle 60 --aim 12"
  "simulate --format json --design tri3 --scatter --throws 20"
  "scatter --throws 60 --format csv"
  "scatter --throws 60"
  "map --x layover=20:60:5 --y wind-angle=40:120:5 --format csv"
  "map --x layover=20:60:4 --y wind-angle=40:120:4 --format json"
  "design list"
  "design show --design tri3"
  "design show --design hex6 --format json"
  "design new --out new.toml"
  "design new --arms 3 --out three.toml"
  "plan --design $here/designs/classic2d-plan.toml --out plan.svg"
  "solve --goal accuracy --max-flights 60"
  "solve --max-flights 60"
  "simulate --model rigid --dt 1e-4 --design classic2d"
  "simulate --spin 99999"
  "simulate --design nosuch"
  "simulate --layover 95"
  "map --x nosuch=1:2:3"
  "solve --free nosuch"
)
differs=0
fingerprint=$(mktemp)
for c in "${commands[@]}"; do
  a=$(mktemp -d); b=$(mktemp -d)
  # shellcheck disable=SC2086
  (cd "$a" && "$old" $c >stdout 2>stderr; echo $? >status)
  # shellcheck disable=SC2086
  (cd "$b" && "$new" $c >stdout 2>stderr; echo $? >status)
  for d in "$a" "$b"; do
    for f in stdout stderr; do grep -vE '[0-9] ms\b|flights in' "$d/$f" >"$d/$f.kept"; rm "$d/$f"; done
  done
  if diff -r "$a" "$b" >/dev/null; then echo "same     $c"; else echo "DIFFERS  $c"; differs=1; fi
  (cd "$b" && find . -type f | sort | xargs sha256sum) >>"$fingerprint"
  rm -rf "$a" "$b"
done
echo "fingerprint $(sha256sum <"$fingerprint" | cut -c1-16) over ${#commands[@]} commands"
rm -f "$fingerprint"
exit $differs
