#!/usr/bin/env bash
# The integrators on one scenario (default: the default job): steps, right-hand-side evaluations,
# wall time and final-position error of dp54, rkf78 and rk8pd at the scenario's tolerances, the
# error against rkf78 and against rk8pd, each at rel_tol 1e-13, abs_tol 1e-12 m; without events,
# with shadow_events, and with shadow_events and switch_events.
# Prints a Markdown table (docs/model.md, "Integrators").
#   scripts/integrator-table.sh [SCENARIO.toml]      needs build/bin/sailprop (scripts/setup.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
scenario="${1:-share/scenarios/acs3-orbit-raising.toml}"
sailprop="${SAILPROP:-build/bin/sailprop}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# Copy of the scenario with [propagation] integrator, rel_tol, abs_tol, shadow_events and
# switch_events set
# (each key replaced or added after the table header), in a temporary folder: relative file names
# in the scenario then resolve through the data directories (share/).
variant() {  # name integrator rel_tol abs_tol events (none, shadow, shadow+switch)
  local out="$work/$1.toml" sh=false sw=false
  [[ "$5" != none ]] && sh=true
  [[ "$5" == shadow+switch ]] && sw=true
  awk -v integ="$2" -v rel="$3" -v abs="$4" -v sh="$sh" -v sw="$sw" '
    /^\[/ { inprop = ($0 ~ /^\[propagation\]/) }
    inprop && /^(integrator|rel_tol|abs_tol|shadow_events|switch_events)[ =]/ { next }
    { print }
    /^\[propagation\]/ {
      print "integrator = \"" integ "\""; print "shadow_events = " sh; print "switch_events = " sw
      if (rel != "") print "rel_tol = " rel
      if (abs != "") print "abs_tol = " abs
    }' "$scenario" >"$out"
  sed -i "s|^name = .*|name = \"$1\"|" "$out"
  "$sailprop" run "$out" -o "$work/$1" >/dev/null 2>&1 || { echo "run $1 failed" >&2; exit 1; }
}

for ev in none shadow shadow+switch; do
  variant "ref78-$ev" rkf78 1e-13 1e-12 "$ev"
  variant "ref8-$ev" rk8pd 1e-13 1e-12 "$ev"
  for m in dp54 rkf78 rk8pd; do variant "$m-$ev" "$m" "" "" "$ev"; done
done

/usr/bin/python3 - "$work" "$scenario" <<'PY'
import json, math, sys
work, scenario = sys.argv[1], sys.argv[2]
def load(name):
    with open(f"{work}/{name}/summary.json") as f:
        return json.load(f)
print(f"{scenario}: final-position error |r - r_ref| [m], r_ref at rel_tol 1e-13, abs_tol 1e-12 m\n")
print("| events | integrator | steps | evaluations | error vs rkf78 1e-13 | error vs rk8pd 1e-13 | wall time [s] |")
print("|---|---|---:|---:|---:|---:|---:|")
for ev in ("none", "shadow", "shadow+switch"):
    refs = [load(f"ref78-{ev}")["final_state_gcrf"]["position_km"], load(f"ref8-{ev}")["final_state_gcrf"]["position_km"]]
    for m in ("dp54", "rkf78", "rk8pd", "ref78", "ref8"):
        s = load(f"{m}-{ev}")
        r = s["final_state_gcrf"]["position_km"]
        errs = [f"{1e3 * math.dist(r, rr):.3g}" for rr in refs]
        label = {"ref78": "rkf78 at 1e-13", "ref8": "rk8pd at 1e-13"}.get(m, m)
        print(f"| {ev} | {label} | {s['steps']} | {s['function_evaluations']} | {errs[0]} | {errs[1]} | {s['run_time_s']:.2f} |")
PY
