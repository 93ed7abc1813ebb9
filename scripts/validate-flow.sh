#!/usr/bin/env bash
# Flow-solver validation runs (not CI: about an hour on 2 cores in all). Builds the release
# preset if needed, writes case variants and results under build/validation/flow/, and prints
# the tables reported in docs/validation/flow-euler.md, laminar-flat-plate.md and
# tmr-flat-plate.md.
#
#   bash scripts/validate-flow.sh [steady] [steady-fine] [fluxes] [pitching-order] [pitching-lusgs]
#                                 [plate] [tmr-plate] [tmr-plate-sst] [rans-wing]
#   (default: all nine)
#
# steady          the steady wing (cases/agard445-wing-steady) on the coarse and medium grids
# steady-fine     the same on the fine grid (76 619 vertices): the time to 8 orders
# fluxes          the five flux schemes on the medium grid, steady wing
# pitching-order  the pitching wing (cases/agard445-wing-pitching) over one period with 20, 40,
#                 80 and 160 steps per period from the steady state: observed order of the BDF2
#                 lift history in the physical step (tools/temporal_order.py), compared from a
#                 quarter period on (the motion starts impulsively: the pitch rate jumps at t = 0)
# pitching-lusgs  the 40-step run again with LU-SGS in pseudo time (up to 150 inner iterations,
#                 3 orders): its lift history against SGS's
# plate           the laminar flat plate (cases/laminar-flat-plate, about 5 minutes): skin
#                 friction against Blasius and the velocity profiles (tools/plate_blasius.py)
# tmr-plate       the NASA TMR turbulent flat plate with SA (cases/tmr-flat-plate, 40 000 SGS
#                 iterations, 24-34 minutes): Cf at x = 0.97 and CD against CFL3D and FUN3D,
#                 Cf(x) against correlations, u+(y+) (tools/plate_turbulent.py)
# tmr-plate-sst   the same plate with SST-2003 (cases/tmr-flat-plate/case-sst.toml, 25 000
#                 iterations, 13-20 minutes), against the TMR's SST results
# rans-wing       the wing with Spalart-Allmaras at Re 1.58e6 on the layered coarse grid
#                 (cases/agard445-wing-steady/case-sa.toml, 800 line-SGS iterations, 7-9
#                 minutes on 2 threads): CL, CD (pressure and friction) and their last changes
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=$root/build/validation/flow
mtsflow=${MTSFLOW:-$root/build/release/app/mtsflow}
python=/usr/bin/python3
tasks=("$@")
[ ${#tasks[@]} -eq 0 ] &&
  tasks=(steady steady-fine fluxes pitching-order pitching-lusgs plate tmr-plate tmr-plate-sst
    rans-wing)
if [ -z "${MTSFLOW:-}" ]; then
  cmake --preset release > /dev/null
  cmake --build --preset release -j "$(nproc)" --target mtsflow > /dev/null
fi
mkdir -p "$out"
section="section_file = \"$root/data/agard445/naca65a004_half_thickness.csv\""

# variant NAME BASE SED-EXPRESSION...: a copy of the case BASE with the edits, in $out/NAME.toml
variant() {
  local name=$1 base=$2
  shift 2
  local args=(-e "")
  for e in "$@"; do args+=(-e "$e"); done
  sed "${args[@]}" "$base" > "$out/$name.toml"
  printf '\n[geometry]\n%s\n' "$section" >> "$out/$name.toml"
}
run() {
  "$mtsflow" --log-level warn --output "$out/$1" run "$out/$1.toml" > "$out/$1.log" 2>&1 ||
    { echo "run $1 failed, see $out/$1.log"; tail -5 "$out/$1.log"; exit 1; }
  grep -h "residual dropped\|inner iterations per step" "$out/$1.log" | sed "s|^|$1: |"
  grep -h "^CL\|final CL" "$out/$1.log" | sed "s|^|$1: |"
}

steady=$root/cases/agard445-wing-steady/case.toml
pitching=$root/cases/agard445-wing-pitching/case.toml
for task in "${tasks[@]}"; do
  case $task in
    steady)
      variant steady-coarse "$steady"
      variant steady-medium "$steady" 's/^level = "coarse"/level = "medium"/'
      run steady-coarse
      run steady-medium
      ;;
    steady-fine)
      variant steady-fine "$steady" 's/^level = "coarse"/level = "fine"/'
      run steady-fine
      ;;
    fluxes)
      for f in roe steger_warming van_leer ausm_plus ausm_plus_up; do
        # The same settings for all five: omega = 1.5 (with omega = 1, the case's setting for
        # Roe, the splittings and AUSM diverge to a plateau at CFL 1000) and 7 orders (the
        # splittings level off near 7.5; docs/validation/flow-euler.md). AUSM+-up diverges to a
        # plateau at CFL 1000 even so: it runs at CFL 20.
        cfl=1000.0
        [ "$f" = ausm_plus_up ] && cfl=20.0
        variant "flux-$f" "$steady" 's/^level = "coarse"/level = "medium"/' "s/^flux = .*/flux = \"$f\"/" \
          's/^lusgs_omega = .*/lusgs_omega = 1.5/' 's/^residual_orders = .*/residual_orders = 7.0/' \
          "s/^cfl = .*/cfl = $cfl/"
        run "flux-$f"
      done
      ;;
    pitching-order)
      period=$($python -c "print(1.0 / 13.5)")
      histories=()
      for n in 20 40 80 160; do
        dt=$($python -c "print(repr($period / $n))")
        variant "pitching-$n" "$pitching" "s/^step_s = .*/step_s = $dt/" "s/^steps = .*/steps = $n/" \
          's/^write_every_steps = .*/write_every_steps = 1000000/' \
          's/^inner_iterations = .*/inner_iterations = 60/' 's/^inner_orders = .*/inner_orders = 4.0/'
        run "pitching-$n"
        histories+=("$out/pitching-$n/history.csv")
      done
      $python "$root/tools/temporal_order.py" --column cl --from "$($python -c "print($period / 4)")" \
        --plot "$out/pitching-order.png" --table "$out/pitching-order.csv" "${histories[@]}"
      ;;
    pitching-lusgs)
      [ -f "$out/pitching-40/history.csv" ] || { echo "run pitching-order first" >&2; exit 1; }
      period=$($python -c "print(1.0 / 13.5)")
      dt=$($python -c "print(repr($period / 40))")
      variant pitching-40-lusgs "$pitching" "s/^step_s = .*/step_s = $dt/" "s/^steps = .*/steps = 40/" \
        's/^write_every_steps = .*/write_every_steps = 1000000/' \
        's/^inner_iterations = .*/inner_iterations = 150/' 's/^inner_orders = .*/inner_orders = 3.0/' \
        's/^implicit = .*/implicit = "lusgs"/' '/^sgs_sweeps/d' 's/^cfl = .*/cfl = 100.0/'
      run pitching-40-lusgs
      $python - "$out/pitching-40/history.csv" "$out/pitching-40-lusgs/history.csv" <<'PY'
import csv, sys
a, b = ([r for r in csv.reader(open(p))][1:] for p in sys.argv[1:3])
d = max(abs(float(x[2]) - float(y[2])) for x, y in zip(a, b))
amp = max(abs(float(x[2])) for x in a)
inner = sum(float(y[7]) for y in b[1:]) / (len(b) - 1)
drop = min(float(y[8]) for y in b[1:])
print(f"LU-SGS: {inner:.1f} inner iterations per step, smallest drop {drop:.2f} orders; "
      f"max |CL_LU-SGS - CL_SGS| = {d:.3e} ({100 * d / amp:.3f} % of the CL amplitude {amp:.5f})")
PY
      ;;
    plate)
      sed -e "" "$root/cases/laminar-flat-plate/case.toml" > "$out/plate.toml"
      run plate
      $python "$root/tools/plate_blasius.py" "$out/plate" --reynolds-per-m 5e4 --table \
        --plot "$out/plate.png"
      ;;
    tmr-plate)
      sed -e "" "$root/cases/tmr-flat-plate/case.toml" > "$out/tmr-plate.toml"
      run tmr-plate
      $python "$root/tools/plate_turbulent.py" "$out/tmr-plate" --reynolds-per-m 5e6 \
        --temperature 300 --table --plot "$out/tmr-plate.png"
      ;;
    tmr-plate-sst)
      sed -e "" "$root/cases/tmr-flat-plate/case-sst.toml" > "$out/tmr-plate-sst.toml"
      run tmr-plate-sst
      $python "$root/tools/plate_turbulent.py" "$out/tmr-plate-sst" --model sst \
        --reynolds-per-m 5e6 --temperature 300 --table --plot "$out/tmr-plate-sst.png"
      ;;
    rans-wing)
      sed -e "s|^boundary_layer = true|boundary_layer = true\n$section|" \
        "$root/cases/agard445-wing-steady/case-sa.toml" > "$out/rans-wing.toml"
      run rans-wing
      tail -n 3 "$out/rans-wing/report.txt"
      awk -F, 'NR > 1 && (NR - 1) % 100 == 0 {
        printf "iteration %5d  drop %.2f orders  CL %.5f  CD %.6f\n", $1, $4, $6, $7 }' \
        "$out/rans-wing/history.csv"
      $python "$root/tools/wing_sections.py" "$out/rans-wing/surface_wing.vtp" \
        --plot "$out/rans-wing-sections.png"
      ;;
    *)
      echo "unknown task '$task' (expected steady, steady-fine, fluxes, pitching-order," \
        "pitching-lusgs, plate, tmr-plate, tmr-plate-sst or rans-wing)" >&2
      exit 1
      ;;
  esac
done
echo "results in $out"
