#!/usr/bin/env bash
# CI stage (run by .ci/run when present): the third-party plugin SDK end to end.
#  1. builds sailforce (reuses the configured build dir, else runs scripts/setup.sh);
#  2. installs it into a fresh temporary prefix and checks the installed layout;
#  3. configures, builds and tests examples/third-party-plugin against that prefix only;
#  4. runs the installed sailprop on the example's scenario with and without drag.exponential and
#     checks summary.json: the model was loaded from the example's build, and drag lowered the orbit.
#   BUILD_DIR=build-x scripts/test-sdk.sh   another sailforce build directory (default build/)
#   KEEP=1 scripts/test-sdk.sh              keep the temporary directory even on success
#   SKIP_BUILD=1 scripts/test-sdk.sh        install the build dir as it is (already built by hand)
# Fails loudly (non-zero exit, "test-sdk: FAIL: ..."); on failure the temporary directory is kept.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT="$PWD"
BUILD_DIR="${BUILD_DIR:-build}"
EXAMPLE="$ROOT/examples/third-party-plugin"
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
  "lib/sailforce/plugins-$ABI/libsailforce_force_gravity.so" share/sailforce/scenarios/two-body-leo.toml; do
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

# --- 3. the example, against the installed prefix only ------------------------------------------------
EX_BUILD="$WORK/example-build"
say "configuring examples/third-party-plugin against the installed prefix"
cmake -S "$EXAMPLE" -B "$EX_BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$PREFIX" \
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_EXPORT_COMPILE_COMMANDS=ON >"$WORK/example-configure.log" 2>&1 || {
  cat "$WORK/example-configure.log" >&2
  fail "configuring the example failed"
}
found_dir="$(sed -n 's/^sailforce_DIR:PATH=//p' "$EX_BUILD/CMakeCache.txt")"
[[ "$(realpath "$found_dir")" == "$(realpath "$PREFIX/lib/cmake/sailforce")" ]] ||
  fail "the example found sailforce in '$found_dir', not in the fresh prefix"
say "building the example"
cmake --build "$EX_BUILD" -j"$(nproc)" >"$WORK/example-build.log" 2>&1 || {
  cat "$WORK/example-build.log" >&2
  fail "building the example failed"
}
# Only installed headers: no include path may point into the sailforce sources or build tree.
if grep -q -e "$ROOT/core" -e "$ROOT/$BUILD_DIR" "$EX_BUILD/compile_commands.json"; then
  fail "the example compiles with include paths into the sailforce tree (compile_commands.json)"
fi
say "running the example's tests"
ctest --test-dir "$EX_BUILD" --output-on-failure -j"$(nproc)" >"$WORK/example-ctest.log" 2>&1 || {
  cat "$WORK/example-ctest.log" >&2
  fail "the example's tests failed"
}
tail -n 3 "$WORK/example-ctest.log" | sed 's/^/  /'

PLUGIN_DIR="$EX_BUILD/lib/sailforce/plugins-$ABI"
PLUGIN="$PLUGIN_DIR/libsailforce_force_drag_exponential.so"
[[ -f "$PLUGIN" ]] || fail "no $PLUGIN"
# Hidden visibility: the descriptor alias is exported, the model's own symbols are not.
nm -D --defined-only "$PLUGIN" | grep -q " sailforce_force_plugin_v$ABI\$" ||
  fail "$PLUGIN does not export sailforce_force_plugin_v$ABI"
if nm -D --defined-only -C "$PLUGIN" | grep -q "drag_exponential::"; then
  fail "$PLUGIN exports symbols of namespace drag_exponential (visibility not hidden)"
fi

# --- 4. the installed sailprop with the example's plugin -------------------------------------------------
SAILPROP="$PREFIX/bin/sailprop"
cd "$WORK"  # sailprop writes results/ relative to the working directory by default
SAILFORCE_PLUGIN_PATH="$PLUGIN_DIR" "$SAILPROP" plugins --json >"$WORK/plugins.json" ||
  fail "sailprop plugins failed"
say "sailprop run leo-drag.toml (gravity + drag.exponential)"
SAILFORCE_PLUGIN_PATH="$PLUGIN_DIR" "$SAILPROP" run "$EXAMPLE/scenario/leo-drag.toml" -o "$WORK/run-drag" \
  >"$WORK/run-drag.log" 2>&1 || {
  cat "$WORK/run-drag.log" >&2
  fail "sailprop run leo-drag.toml failed"
}
sed 's/^/  /' "$WORK/run-drag.log"
say "sailprop run leo-gravity-only.toml (the reference without drag)"
SAILFORCE_PLUGIN_PATH="$PLUGIN_DIR" "$SAILPROP" run "$EXAMPLE/scenario/leo-gravity-only.toml" \
  -o "$WORK/run-nodrag" >"$WORK/run-nodrag.log" 2>&1 || {
  cat "$WORK/run-nodrag.log" >&2
  fail "sailprop run leo-gravity-only.toml failed"
}
sed 's/^/  /' "$WORK/run-nodrag.log"

python3 - "$WORK" "$PREFIX" "$PLUGIN" <<'EOF' || fail "summary.json checks failed (above)"
import json, os, sys

work, prefix, plugin = sys.argv[1:4]
errors = []

def load(path):
    with open(path) as f:
        return json.load(f)

plugins = load(os.path.join(work, "plugins.json"))
by_model = {m: e for e in plugins["files"] for m in e["models"] if e["status"] == "loaded"}
refused = [e["message"] for e in plugins["files"] if e["status"] != "loaded"]
if refused:
    errors.append("sailprop plugins refused: " + "; ".join(refused))
drag_file = by_model.get("drag.exponential", {}).get("file", "")
if os.path.realpath(drag_file) != os.path.realpath(plugin):
    errors.append(f"drag.exponential loaded from '{drag_file}', expected {plugin}")
gravity_file = by_model.get("gravity", {}).get("file", "")
if not os.path.realpath(gravity_file).startswith(os.path.realpath(prefix) + os.sep):
    errors.append(f"gravity loaded from '{gravity_file}', not from the installed prefix")

drag = load(os.path.join(work, "run-drag", "summary.json"))
ref = load(os.path.join(work, "run-nodrag", "summary.json"))
for name, s in (("leo-drag", drag), ("leo-gravity-only", ref)):
    if s.get("status") != "completed":
        errors.append(f"{name}: status {s.get('status')!r} ({s.get('message', '')})")
models = {p["model"]: p for p in drag.get("plugins", [])}
entry = models.get("drag.exponential")
if not entry:
    errors.append("leo-drag summary.json does not list drag.exponential among its plugins")
elif entry.get("file") != os.path.basename(plugin) or entry.get("plugin") != "drag_exponential":
    errors.append(f"leo-drag summary.json lists drag.exponential as {entry}")
if "drag.exponential" in {p["model"] for p in ref.get("plugins", [])}:
    errors.append("leo-gravity-only must not use drag.exponential")

a0, a1 = drag["initial"]["semi_major_axis_km"], drag["final"]["semi_major_axis_km"]
h0, h1 = drag["initial"]["radial_altitude_km"], drag["final"]["radial_altitude_km"]
r0, r1 = ref["initial"]["semi_major_axis_km"], ref["final"]["semi_major_axis_km"]
print(f"  with drag:    a {a0:.6f} -> {a1:.6f} km (change {a1 - a0:+.6f} km), "
      f"altitude {h0:.3f} -> {h1:.3f} km")
print(f"  without drag: a {r0:.6f} -> {r1:.6f} km (change {r1 - r0:+.6f} km)")
if abs(a0 - r0) > 1e-6:
    errors.append(f"the two scenarios start from different orbits (a = {a0} vs {r0} km)")
# Drag must lower the orbit clearly (> 0.1 km; gravity alone keeps a to ~1e-6 km) ...
if not a1 < a0 - 0.1:
    errors.append(f"semi-major axis did not decrease under drag: {a0} -> {a1} km")
if not h1 < h0:
    errors.append(f"altitude did not decrease under drag: {h0} -> {h1} km")
# ... and end below the same case without drag.
if not a1 < r1 - 0.1:
    errors.append(f"final semi-major axis with drag ({a1} km) is not below the one without ({r1} km)")

for e in errors:
    print("test-sdk: FAIL:", e, file=sys.stderr)
sys.exit(1 if errors else 0)
EOF

say "OK in $((SECONDS - start)) s (sailforce ABI $ABI, installed prefix layout checked, example built and" \
  "tested against it, drag.exponential loaded and lowering the orbit)"
