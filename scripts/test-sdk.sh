#!/usr/bin/env bash
# CI stage (run by .ci/run when present): the third-party plugin SDK end to end.
#  1. builds sailforce (reuses the configured build dir, else runs scripts/setup.sh);
#  2. installs it into a fresh temporary prefix and checks the installed layout;
#  3. configures, builds and tests examples/third-party-plugin (a force model) and
#     examples/third-party-law (an attitude law) against that prefix only;
#  4. runs the installed sailprop on the force example's scenario with and without
#     thrust.solar-electric and checks summary.json: the model was loaded from the example's build,
#     and the thruster raised the orbit by what Gauss's equation gives for the time it was lit;
#     then on the law example's scenario with user.cone-clock and with the shipped
#     fixed-pitch law at the same angles: the law was loaded from the example's build, and the two
#     runs end in the same state.
#   BUILD_DIR=build-x scripts/test-sdk.sh   another sailforce build directory (default build/)
#   KEEP=1 scripts/test-sdk.sh              keep the temporary directory even on success
#   SKIP_BUILD=1 scripts/test-sdk.sh        install the build dir as it is (already built by hand)
# Fails loudly (non-zero exit, "test-sdk: FAIL: ..."); on failure the temporary directory is kept.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT="$PWD"
BUILD_DIR="${BUILD_DIR:-build}"
EXAMPLE="$ROOT/examples/third-party-plugin"
LAW_EXAMPLE="$ROOT/examples/third-party-law"
start=$SECONDS

say() { echo "test-sdk: $*"; }
fail() {
  echo "test-sdk: FAIL: $*" >&2
  exit 1
}
command -v python3 >/dev/null || fail "python3 is needed for the summary.json checks (apt-get install python3)"

WORK="$(mktemp -d "${TMPDIR:-/tmp}/sailforce-sdk.XXXXXX")"
cleanup() {
  local rc=$?
  if [[ $rc -eq 0 && -z "${KEEP:-}" ]]; then
    rm -rf "$WORK"
  else
    echo "test-sdk: files kept in $WORK" >&2
  fi
}
trap cleanup EXIT
PREFIX="$WORK/prefix"

# --- 1. sailforce itself ------------------------------------------------------------------------
if [[ -n "${SKIP_BUILD:-}" ]]; then
  say "SKIP_BUILD set: using $BUILD_DIR as it is"
elif [[ -f "$BUILD_DIR/CMakeCache.txt" ]]; then
  say "building $BUILD_DIR"
  cmake --build "$BUILD_DIR" -j"$(nproc)" >"$WORK/build.log" 2>&1 || {
    tail -n 50 "$WORK/build.log" >&2
    fail "cmake --build $BUILD_DIR failed"
  }
else
  say "$BUILD_DIR is not configured: running scripts/setup.sh"
  BUILD_DIR="$BUILD_DIR" bash scripts/setup.sh || fail "scripts/setup.sh failed"
fi
[[ -x "$BUILD_DIR/bin/sailprop" ]] || fail "$BUILD_DIR/bin/sailprop was not built"


# --- 2. install -------------------------------------------------------------------------------------
say "installing into $PREFIX"
cmake --install "$BUILD_DIR" --prefix "$PREFIX" >"$WORK/install.log" || {
  cat "$WORK/install.log" >&2
  fail "cmake --install failed"
}
CONFIG="$PREFIX/lib/cmake/sailforce/sailforceConfig.cmake"
[[ -f "$CONFIG" ]] || fail "no $CONFIG (is the libdir not lib/?)"
ABI="$(sed -n 's/^set(SAILFORCE_FORCE_PLUGIN_ABI \([0-9][0-9]*\))$/\1/p' "$CONFIG")"
[[ -n "$ABI" ]] || fail "cannot read SAILFORCE_FORCE_PLUGIN_ABI from $CONFIG"
for f in bin/sailprop lib/libsailforce_force_api.so "lib/libsailforce_force_api.so.$ABI" \
  lib/cmake/sailforce/sailforceConfigVersion.cmake lib/cmake/sailforce/sailforceTargets.cmake \
  lib/cmake/sailforce/SailforceForcePlugin.cmake include/sailforce/plugin.hpp \
  include/sailforce/force_api_export.h include/sailforce/build_id.hpp \
  "lib/sailforce/plugins-$ABI/libsailforce_force_gravity.so" "lib/sailforce/plugins-$ABI/libsailforce_force_attitude_laws.so" \
  include/sailforce/attitude_law.hpp share/sailforce/scenarios/two-body-leo.toml; do
  [[ -e "$PREFIX/$f" ]] || fail "installed tree lacks $f"
done
for f in share/doc/sailforce/LICENSE share/doc/sailforce/README.md share/doc/sailforce/writing-a-plugin.md \
  lib/pkgconfig/sailforce-plugin-api.pc; do
  [[ -e "$PREFIX/$f" ]] || fail "installed tree lacks $f"
done
# pkg-config must resolve the plugin API from the prefix alone (it needs pkg-config itself).
if command -v pkg-config >/dev/null; then
  pc_flags="$(PKG_CONFIG_PATH="$PREFIX/lib/pkgconfig" pkg-config --cflags --libs sailforce-plugin-api)" ||
    fail "pkg-config cannot resolve sailforce-plugin-api from $PREFIX/lib/pkgconfig"
  pc_include="$(PKG_CONFIG_PATH="$PREFIX/lib/pkgconfig" pkg-config --variable=includedir sailforce-plugin-api)"
  [[ "$(realpath "$pc_include")" == "$(realpath "$PREFIX/include")" && "$pc_flags" == *"-lsailforce_force_api"* ]] ||
    fail "pkg-config flags do not point into the prefix: $pc_flags"
fi
[[ ! -e "$PREFIX/include/sailforce/host" ]] || fail "host headers must not be installed (plugins see only the API)"
# The installed app must run on the installed library, not on the build tree's.
api_lib="$(ldd "$PREFIX/bin/sailprop" | awk '/libsailforce_force_api/ {print $3}')"
[[ "$(realpath "$api_lib")" == "$(realpath "$PREFIX/lib")"/* ]] ||
  fail "installed sailprop resolves libsailforce_force_api to '$api_lib', not into $PREFIX/lib"

# --- 3. the examples, against the installed prefix only ------------------------------------------------
# build_example SOURCE BUILD LABEL: configure, build and test one example against $PREFIX alone.
build_example() {
  local src="$1" build="$2" label="$3"
  say "configuring $label against the installed prefix"
  cmake -S "$src" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$PREFIX" \
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_EXPORT_COMPILE_COMMANDS=ON >"$build.configure.log" 2>&1 || {
    cat "$build.configure.log" >&2
    fail "configuring $label failed"
  }
  local found_dir
  found_dir="$(sed -n 's/^sailforce_DIR:PATH=//p' "$build/CMakeCache.txt")"
  [[ "$(realpath "$found_dir")" == "$(realpath "$PREFIX/lib/cmake/sailforce")" ]] ||
    fail "$label found sailforce in '$found_dir', not in the fresh prefix"
  say "building $label"
  cmake --build "$build" -j"$(nproc)" >"$build.build.log" 2>&1 || {
    cat "$build.build.log" >&2
    fail "building $label failed"
  }
  # Only installed headers: no include path may point into the sailforce sources or build tree.
  if grep -q -e "$ROOT/core" -e "$ROOT/$BUILD_DIR" "$build/compile_commands.json"; then
    fail "$label compiles with include paths into the sailforce tree (compile_commands.json)"
  fi
  say "running the tests of $label"
  ctest --test-dir "$build" --output-on-failure --no-tests=error -j"$(nproc)" >"$build.ctest.log" 2>&1 || {
    cat "$build.ctest.log" >&2
    fail "the tests of $label failed"
  }
  tail -n 3 "$build.ctest.log" | sed 's/^/  /'
}
EX_BUILD="$WORK/example-build"
LAW_BUILD="$WORK/law-example-build"
build_example "$EXAMPLE" "$EX_BUILD" "examples/third-party-plugin"
build_example "$LAW_EXAMPLE" "$LAW_BUILD" "examples/third-party-law"

PLUGIN_DIR="$EX_BUILD/lib/sailforce/plugins-$ABI"
PLUGIN="$PLUGIN_DIR/libsailforce_force_solar_electric.so"
[[ -f "$PLUGIN" ]] || fail "no $PLUGIN"
# Hidden visibility: the descriptor alias is exported, the model's own symbols are not.
nm -D --defined-only "$PLUGIN" | grep -q " sailforce_force_plugin_v$ABI\$" ||
  fail "$PLUGIN does not export sailforce_force_plugin_v$ABI"
if nm -D --defined-only -C "$PLUGIN" | grep -q "solar_electric::"; then
  fail "$PLUGIN exports symbols of namespace solar_electric (visibility not hidden)"
fi
LAW_PLUGIN_DIR="$LAW_BUILD/lib/sailforce/plugins-$ABI"
LAW_PLUGIN="$LAW_PLUGIN_DIR/libsailforce_force_cone_clock.so"
[[ -f "$LAW_PLUGIN" ]] || fail "no $LAW_PLUGIN"
nm -D --defined-only "$LAW_PLUGIN" | grep -q " sailforce_force_plugin_v$ABI\$" ||
  fail "$LAW_PLUGIN does not export sailforce_force_plugin_v$ABI"

# --- 4. the installed sailprop with the examples' plugins ------------------------------------------------
SAILPROP="$PREFIX/bin/sailprop"
cd "$WORK"  # sailprop writes results/ relative to the working directory by default
SAILFORCE_PLUGIN_PATH="$PLUGIN_DIR:$LAW_PLUGIN_DIR" "$SAILPROP" plugins --json >"$WORK/plugins.json" ||
  fail "sailprop plugins failed"
# run_case PLUGIN_PATH SCENARIO OUT WHAT: the installed sailprop on one scenario, its log shown.
run_case() {
  local path="$1" scenario="$2" out="$3" what="$4"
  say "sailprop run $(basename "$scenario") ($what)"
  SAILFORCE_PLUGIN_PATH="$path" "$SAILPROP" run "$scenario" -o "$WORK/$out" >"$WORK/$out.log" 2>&1 || {
    cat "$WORK/$out.log" >&2
    fail "sailprop run $(basename "$scenario") failed"
  }
  sed 's/^/  /' "$WORK/$out.log"
}
run_case "$PLUGIN_DIR" "$EXAMPLE/scenario/leo-thrust.toml" run-thrust "gravity + thrust.solar-electric"
run_case "$PLUGIN_DIR" "$EXAMPLE/scenario/leo-coast.toml" run-coast "the reference without thrust"
run_case "$LAW_PLUGIN_DIR" "$LAW_EXAMPLE/scenario/leo-cone-clock.toml" run-cone-clock "steered by user.cone-clock"
run_case "$LAW_PLUGIN_DIR" "$LAW_EXAMPLE/scenario/leo-fixed-pitch.toml" run-fixed-pitch "the shipped fixed-pitch"

python3 - "$WORK" "$PREFIX" "$PLUGIN" "$LAW_PLUGIN" <<'EOF' || fail "summary.json checks failed (above)"
import json, os, sys

work, prefix, plugin, law_plugin = sys.argv[1:5]
errors = []

def load(path):
    with open(path) as f:
        return json.load(f)

plugins = load(os.path.join(work, "plugins.json"))
by_model = {m: e for e in plugins["files"] for m in e["models"] if e["status"] == "loaded"}
refused = [e["message"] for e in plugins["files"] if e["status"] != "loaded"]
if refused:
    errors.append("sailprop plugins refused: " + "; ".join(refused))
thrust_file = by_model.get("thrust.solar-electric", {}).get("file", "")
if os.path.realpath(thrust_file) != os.path.realpath(plugin):
    errors.append(f"thrust.solar-electric loaded from '{thrust_file}', expected {plugin}")
gravity_file = by_model.get("gravity", {}).get("file", "")
if not os.path.realpath(gravity_file).startswith(os.path.realpath(prefix) + os.sep):
    errors.append(f"gravity loaded from '{gravity_file}', not from the installed prefix")

thrust = load(os.path.join(work, "run-thrust", "summary.json"))
ref = load(os.path.join(work, "run-coast", "summary.json"))
for name, s in (("leo-thrust", thrust), ("leo-coast", ref)):
    if s.get("status") != "completed":
        errors.append(f"{name}: status {s.get('status')!r} ({s.get('message', '')})")
models = {p["model"]: p for p in thrust.get("plugins", [])}
entry = models.get("thrust.solar-electric")
if not entry:
    errors.append("leo-thrust summary.json does not list thrust.solar-electric among its plugins")
elif entry.get("file") != os.path.basename(plugin) or entry.get("plugin") != "solar_electric":
    errors.append(f"leo-thrust summary.json lists thrust.solar-electric as {entry}")
if "thrust.solar-electric" in {p["model"] for p in ref.get("plugins", [])}:
    errors.append("leo-coast must not use thrust.solar-electric")

a0, a1 = thrust["initial"]["semi_major_axis_km"], thrust["final"]["semi_major_axis_km"]
r0, r1 = ref["initial"]["semi_major_axis_km"], ref["final"]["semi_major_axis_km"]
# Gauss's equation for a constant tangential acceleration f = T/m on a near-circular orbit,
# da/dt = 2 f sqrt(a^3/mu), over the time the arrays were lit (the shadow from summary.json;
# the penumbra, a few seconds per orbit at 700 km, counts as shadow here).
mu_km3ps2, thrust_n, mass_kg = 398600.4415, 1e-3, 16.0
duration_s = 86400.0 * thrust["duration_done_days"]
lit_s = duration_s - thrust["eclipses"]["time_in_shadow_s"]
a_mid = 0.5 * (a0 + a1)
expected = 2.0 * (thrust_n / mass_kg) * 1e-3 * (a_mid**3 / mu_km3ps2) ** 0.5 * lit_s
print(f"  with thrust:    a {a0:.6f} -> {a1:.6f} km (change {a1 - a0:+.6f} km; Gauss, {lit_s:.0f} s lit: "
      f"{expected:+.6f} km)")
print(f"  without thrust: a {r0:.6f} -> {r1:.6f} km (change {r1 - r0:+.6f} km)")
if abs(a0 - r0) > 1e-6:
    errors.append(f"the two scenarios start from different orbits (a = {a0} vs {r0} km)")
if not lit_s < duration_s:
    errors.append("leo-thrust saw no shadow: the shadow gating is not exercised")
# Within 3 % of Gauss (the orbit's small eccentricity and the penumbra are the difference) ...
if not abs((a1 - a0) / expected - 1.0) < 0.03:
    errors.append(f"semi-major axis changed by {a1 - a0} km under thrust, Gauss gives {expected} km")
# ... and clearly above the same case without thrust (gravity alone keeps a to ~1e-6 km).
if not a1 > r1 + 1.0:
    errors.append(f"final semi-major axis with thrust ({a1} km) is not above the one without ({r1} km)")

# The steering-law example: listed with its kind, loaded from its build, and flying like the
# shipped fixed-pitch law at the same angles (two implementations of one convention).
law_entry = next((e for e in plugins["files"] if "user.cone-clock" in e.get("laws", [])), {})
if os.path.realpath(law_entry.get("file", "")) != os.path.realpath(law_plugin):
    errors.append(f"user.cone-clock loaded from '{law_entry.get('file', '')}', expected {law_plugin}")
elif law_entry.get("entries") != [{"name": "user.cone-clock", "kind": "attitude law"}]:
    errors.append(f"sailprop plugins --json lists the law's entries as {law_entry.get('entries')}")
shipped = {e["plugin"]: e for e in plugins["files"] if e["status"] == "loaded"}.get("attitude_laws", {})
if not os.path.realpath(shipped.get("file", "")).startswith(os.path.realpath(prefix) + os.sep):
    errors.append("the shipped attitude laws were not loaded from the installed prefix")
cone = load(os.path.join(work, "run-cone-clock", "summary.json"))
pitch = load(os.path.join(work, "run-fixed-pitch", "summary.json"))
for name, s in (("leo-cone-clock", cone), ("leo-fixed-pitch", pitch)):
    if s.get("status") != "completed":
        errors.append(f"{name}: status {s.get('status')!r} ({s.get('message', '')})")
if cone.get("attitude_law") != "user.cone-clock":
    errors.append(f"leo-cone-clock flew {cone.get('attitude_law')!r}, not user.cone-clock")
rc = cone["final_state_gcrf"]["position_km"]
rp = pitch["final_state_gcrf"]["position_km"]
gap_km = sum((a - b) ** 2 for a, b in zip(rc, rp)) ** 0.5
da = cone["final"]["semi_major_axis_km"] - cone["initial"]["semi_major_axis_km"]
print(f"  user.cone-clock vs fixed-pitch: final positions {gap_km * 1e3:.3e} m apart; a changed {da * 1e3:+.3f} m")
# Equal up to rounding (the two normals differ in the last bits); the sail must also have done
# something: SRP at 35 deg changes a by metres in half a day.
if not gap_km < 1e-6:
    errors.append(f"user.cone-clock and fixed-pitch end {gap_km} km apart")
if not abs(da) > 1e-3:
    errors.append(f"leo-cone-clock: a changed by only {da} km (is SRP acting?)")

for e in errors:
    print("test-sdk: FAIL:", e, file=sys.stderr)
sys.exit(1 if errors else 0)
EOF

say "OK in $((SECONDS - start)) s (sailforce ABI $ABI, installed prefix layout checked, both examples built" \
  "and tested against it, thrust.solar-electric loaded and raising the orbit as Gauss says," \
  "user.cone-clock loaded and flying like fixed-pitch)"
