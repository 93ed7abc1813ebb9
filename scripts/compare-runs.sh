#!/usr/bin/env bash
# Same bits before and after a change: runs every example case (shortened where a full run takes
# minutes) and a few command-line test cases with one binary into a folder, then compares two
# such folders file by file (history CSV, ParaView .vtu/.vtp files, .pvd series).
#
#   bash scripts/compare-runs.sh run BINARY FOLDER [THREADS]   # runs the set into FOLDER
#   bash scripts/compare-runs.sh diff FOLDER_A FOLDER_B        # lists every file that differs
#
# The reference grids are generated once into FOLDER/cache and shared by the runs of that set.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"

# name | case file | replacements (sed expressions, ';'-separated) shortening the run
cases=(
  "box-motion|cases/box-motion/case.toml|"
  "sphere-in-box|cases/sphere-in-box/case.toml|s/^steps = 50/steps = 10/"
  "agard445-modes|cases/agard445-modes/case.toml|s/^steps = 10000/steps = 2000/"
  "store-6dof|cases/store-6dof/case.toml|s/^steps = 1000/steps = 200/"
  "agard445-store|cases/agard445-store/case.toml|s/^steps = 500/steps = 20/"
  "sphere-steady|cases/sphere-steady/case.toml|s/^max_iterations = .*/max_iterations = 150/"
  "wing-steady|cases/agard445-wing-steady/case.toml|s/^max_iterations = .*/max_iterations = 40/"
  "wing-pitching|cases/agard445-wing-pitching/case.toml|s/^steps = 80/steps = 3/;s/^initial_orders = 8.0/initial_orders = 8.0\ninitial_iterations = 40/;s/^write_every_steps = 10/write_every_steps = 1/"
  "laminar-plate|cases/laminar-flat-plate/case.toml|s/^max_iterations = .*/max_iterations = 60/"
  "tmr-plate-sa|cases/tmr-flat-plate/case.toml|s/^max_iterations = .*/max_iterations = 40/"
  "tmr-plate-sst|cases/tmr-flat-plate/case-sst.toml|s/^max_iterations = .*/max_iterations = 40/"
  "naca-sa|cases/tmr-naca0012/case.toml|s/^max_iterations = .*/max_iterations = 30/"
)

box_case() {  # name, [grid.motion] lines, extra [flow] lines, floor kind
  cat <<EOF
[case]
name = "$1"
[time]
step_s = 0.002
steps = 6
[output]
write_every_steps = 3
[[grid]]
name = "box"
[grid.mesh]
source = "structured_box"
element = "mixed"
min_m = [-1.0, -1.0, -1.0]
max_m = [1.0, 1.0, 1.0]
cells = [4, 4, 4]
perturbation = 0.1
[grid.motion]
$2
[flow]
mode = "unsteady"
mach = 0.6
inner_iterations = 3
second_order = true
$3
EOF
  for m in xmin xmax ymin ymax zmax; do
    printf '[[flow.boundary]]\nmarker = "%s"\nkind = "farfield"\n' "$m"
  done
  printf '[[flow.boundary]]\nmarker = "zmin"\nkind = "%s"\n' "$4"
}

deform='kind = "deform"
box_min_m = [-1.0, -1.0, -1.0]
box_max_m = [1.0, 1.0, 1.0]
amplitude_m = 0.05
frequency_hz = 20.0
twist = 0.3'
pitch='kind = "pitch"
centre_m = [0.1, 0.0, 0.0]
amplitude_deg = 5.0
frequency_hz = 20.0'

run_set() {
  local binary folder threads work
  binary="$(realpath "$1")"
  folder="$(realpath -m "$2")"
  threads="${3:-2}"
  mkdir -p "$folder/cache"
  for entry in "${cases[@]}"; do
    IFS='|' read -r name file edits <<<"$entry"
    # The shortened case sits beside the originals so that its relative paths still resolve.
    work="$root/cases/.compare-$name"
    mkdir -p "$work"
    sed -e "${edits:-s/^//}" "$root/$file" >"$work/case.toml"
    run_one "$binary" "$folder" "$threads" "$name" "$work/case.toml"
    rm -rf "$work"
  done
  work="$(mktemp -d)"
  box_case deforming-sa-box "$deform" $'model = "sa"\nreynolds_number = 1.0e5' no_slip_wall \
    >"$work/deform-sa.toml"
  box_case deforming-box "$deform" "" slip_wall >"$work/deform.toml"
  box_case pitching-box "$pitch" "" farfield >"$work/pitch.toml"
  for name in deform-sa deform pitch; do
    run_one "$binary" "$folder" "$threads" "box-$name" "$work/$name.toml"
  done
  rm -rf "$work"
}

run_one() {  # binary, folder, threads, name, case file
  local out="$2/$4"
  rm -rf "$out"
  mkdir -p "$out"
  ln -s "$2/cache" "$out/cache"
  echo "== $4"
  if ! "$1" --threads "$3" --output "$out" run "$5" >"$out/log.txt" 2>&1; then
    echo "   exit code $? (see $out/log.txt)"
  fi
}

diff_sets() {
  local a b rel differ=0 same=0
  a="$(realpath "$1")"
  b="$(realpath "$2")"
  while IFS= read -r -d '' f; do
    rel="${f#"$a"/}"
    case "$rel" in cache/*) continue ;; esac
    if [ ! -f "$b/$rel" ]; then
      echo "missing in $2: $rel"
      differ=$((differ + 1))
    elif cmp -s "$f" "$b/$rel"; then
      same=$((same + 1))
    else
      echo "differs: $rel"
      differ=$((differ + 1))
    fi
  done < <(find "$a" -path "$a/cache" -prune -o -type f \
    \( -name '*.csv' -o -name '*.vtu' -o -name '*.vtp' -o -name '*.pvd' \) -print0 | sort -z)
  echo "$same files identical, $differ differ or are missing"
  [ "$differ" -eq 0 ]
}

case "${1:-}" in
  run) run_set "$2" "$3" "${4:-2}" ;;
  diff) diff_sets "$2" "$3" ;;
  *)
    echo "usage: $0 run BINARY FOLDER [THREADS] | diff FOLDER_A FOLDER_B" >&2
    exit 1
    ;;
esac
