#!/usr/bin/env bash
# Refactoring check: the same commands, run by two boomsim binaries, give the same bytes.
#
#   tests/tools/same-output.sh BEFORE_BINARY AFTER_BINARY
#
# Each command of the list below runs in an empty folder of its own, once with each binary. Its
# exit status, standard output, standard error and every file it writes are compared byte for
# byte; any difference is printed and the script exits 1. At the end it prints the list's
# fingerprint: the SHA-256 of everything the commands produced (the same for both binaries when
# they agree), so that a note can say "these commands, this fingerprint".
#
# Build the "before" binary from the commit before a refactor (`git worktree add`, `cargo build
# --release`), the "after" one from the refactor; both must be release builds of the same
# features. The list covers every command and output format, both models, the arm wake, the
# presets, the left hand, events, maps, scatters, solve, design new, plan, solid and the figures.
set -euo pipefail
if [ $# -ne 2 ]; then
    echo "usage: $0 BEFORE_BINARY AFTER_BINARY" >&2
    exit 2
fi
before=$(realpath "$1")
after=$(realpath "$2")
here=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Both run as `boomsim` (clap's usage line names the binary's file).
mkdir -p "$work/bin/before" "$work/bin/after"
cp "$before" "$work/bin/before/boomsim"
cp "$after" "$work/bin/after/boomsim"
before=$work/bin/before/boomsim
after=$work/bin/after/boomsim

# One command a line, the arguments after `boomsim`. A line may set up files first with the
# `design new --out new.toml` that the next line uses: each line runs in a fresh folder where
# `new.toml` (from `design new --out new.toml`) is already present.
commands=(
    "simulate"
    "simulate --format json"
    "simulate --format csv"
    "simulate --design tri3 --wind 2 --wind-angle 60"
    "simulate --design hex6 --inflow momentum"
    "simulate --model rigid"
    "simulate --model rigid --dt 1e-4 --format csv"
    "simulate --model rigid --design tri3 --inflow momentum --format json"
    "simulate --preset fine --format csv"
    "simulate --hand left --format json"
    "simulate --throws 20"
    "simulate --design new.toml"
    "simulate --design new.toml --model rigid --format csv"
    "simulate --design new.toml --tune dingle.twist=2 --format json"
    "simulate --spin 100"
    "design show --design tri3"
    "design show --design new.toml --format json"
    "design new --out other.toml --elbow 110"
    "solve"
    "solve --wind 3 --format json"
    "solve --goal accuracy --out found.toml"
    "solve --design new.toml --free dingle.twist,lift.twist --spin 18 --speed 14"
    "solve --hand left --design tri3"
    "map --format csv"
    "map --format svg --out map.svg"
    "map --model rigid --x layover=20:60:5 --y wind-angle=40:120:5 --format csv"
    "scatter --throws 200 --format csv"
    "scatter --throws 200 --out scatter.png"
    "compare --format csv"
    "compare --out compare.svg"
    "render --out figs"
    "render --format svg --out figs --design tri3 --inflow momentum"
    "render --format pdf --out figs --figure compare --figure top"
    "render --figure plan --figure solid --design new.toml --out figs"
    "render --hand left --figure top --out figs"
    "plan --design new.toml --out plan.pdf"
    "plan --design tri3 --paper a4 --out plan.svg"
    "solid --design new.toml --out new.stl"
    "solid --design new.toml --hand left --out left.stl"
    "completions bash"
    "man --out man"
    "--help"
    "simulate --help"
    "simulate --design tri3"
    "simulate --design hex6 --preset fine"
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
    "render --help"
    "render --figure nosuch --out figs"
    "render --figure angles --figure angles --figure spin-speed --out figs"
    "simulate --design $here/designs/classic2d-plan.toml --tune lift.length=1"
    "simulate --design $here/designs/classic2d-plan.toml --tune lift.twist=1 --tune elbow=100 --tune all.chord=6 --format json"
    "map --design $here/designs/classic2d-plan.toml --tune dingle.twist=1 --x elbow=100:120:10 --y lift.twist=-1:1:1 --format csv"
    "map --design $here/designs/classic2d-plan.toml --x lift.length=1:30:29 --y layover=20:40:20 --format csv"
    "solve --design $here/designs/classic2d-plan.toml --free elbow,dingle.twist --max-flights 60"
    "simulate --design $here/designs/classic2d-plan.toml --tune all.length=25 --format csv"
)

status=0
: >"$work/all"
for i in "${!commands[@]}"; do
    line=${commands[$i]}
    for which in before after; do
        dir="$work/$which/$i"
        mkdir -p "$dir"
        bin=$before
        [ "$which" = after ] && bin=$after
        (cd "$dir" && "$bin" design new --out new.toml >/dev/null 2>&1)
        # shellcheck disable=SC2086 # the line is a list of words
        (cd "$dir" && "$bin" $line >stdout 2>stderr; echo "$?" >status) || true
        # Wall times are the only bytes allowed to differ: lines naming one are left out.
        for f in stdout stderr; do
            grep -vE '[0-9] ms\b|flights in' "$dir/$f" >"$dir/$f.kept" || true
            rm "$dir/$f"
        done
    done
    if ! diff -r "$work/before/$i" "$work/after/$i" >"$work/diff" 2>&1; then
        echo "DIFFERENT: boomsim $line" >&2
        head -20 "$work/diff" >&2
        status=1
    fi
    (cd "$work/after/$i" && find . -type f | LC_ALL=C sort | xargs sha256sum) >>"$work/all"
done
echo "${#commands[@]} commands; fingerprint $(sha256sum <"$work/all" | cut -c1-16)"
if [ $status -eq 0 ]; then
    echo "every output the same bytes"
fi
exit $status
