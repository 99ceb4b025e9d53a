"""Per-state cost of sailforce.evaluate at N = 10^5 states (docs/python.md, "Cost per state"),
to set beside bench_radiation's BM_SphericalOpticalPrp / BM_SphericalIdealPrp medians.

    PYTHONPATH=build/python python3 bench/python_evaluate.py [--n 100000] [--reps 7]
        [--cxx-bench build/bin]

With --cxx-bench (the folder of bench_radiation and bench_evaluate), two C++ references run in
the same command, before and after the Python measurements (the machine is shared and noisy):
bench_evaluate, the same model through the plugin host per state as evaluate() does it (host
context with the model's needs, n given, one virtual call), and bench_radiation, the model's math
alone; the rows they match get their ratios: "x model" to BM_EvaluateOneState (10^5 states, the
inputs and results streamed from memory as here), "x model (in cache)" to
BM_EvaluateOneStateInCache (4096 states that stay in cache), "x math" to bench_radiation.

Each configuration is one model alone (prp.spherical.optical or .ideal) with a constant 400 W/m^2
flux, as in the benchmark, and the sail normals given; then the same with the host's shadow on,
with the attitude law deciding n, with the diagnostics, and with Knocke's flux. CPU time of the
calling process (the work runs on one thread)."""

import argparse
import json
import statistics
import subprocess
import time

import numpy as np

import sailforce

BASE = {
    "name": "bench",
    "epoch": {"utc": "2023-01-15T00:00:00"},
    "orbit": {"altitude_km": 715.0, "inclination_deg": 98.249, "ltan_h": 12.0},
    "spacecraft": {"characteristic_acceleration_mm_s2": 0.045, "optics": "acs3"},
    "attitude": {"law": "orbit-raising"},
    "propagation": {"duration_days": 1.0},
}


def scenario(model, flux="constant", shadow="none"):
    force = {"model": model, "flux": flux}
    if flux == "constant":
        force.update(albedo_W_m2=150.0, infrared_W_m2=250.0)  # S = 400 W/m^2, the benchmark's
    return sailforce.Scenario.from_dict({**BASE, "forces": [force], "environment": {"shadow": shadow}})


def states(n, seed=1):
    # As bench_radiation: LEO positions 300-2000 km in random directions, random normals.
    rng = np.random.default_rng(seed)
    u = rng.normal(size=(n, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    r = u * (sailforce.EARTH_RADIUS_M + rng.uniform(300e3, 2000e3, (n, 1)))
    nh = rng.normal(size=(n, 3))
    nh /= np.linalg.norm(nh, axis=1, keepdims=True)
    v = np.cross(u, nh)  # any velocity perpendicular to r
    v *= 7.5e3 / np.linalg.norm(v, axis=1, keepdims=True)
    t = np.linspace(0.0, 86400.0, n)
    return t, r, v, nh


def per_state_ns(sc, t, r, v, nh, reps, diagnostics=False):
    sailforce.evaluate(sc, t[:10], r[:10], None if nh is None else nh[:10], v_gcrf_mps=v[:10])  # compose once
    times = []
    for _ in range(reps):
        c0 = time.process_time()
        sailforce.evaluate(sc, t, r, nh, v_gcrf_mps=v, diagnostics=diagnostics)
        times.append(time.process_time() - c0)
    return statistics.median(times) / len(t) * 1e9


MATH_BENCHMARK = {"prp.spherical.optical": "BM_SphericalOpticalPrp", "prp.spherical.ideal": "BM_SphericalIdealPrp"}
SHORT = {"prp.spherical.optical": "optical", "prp.spherical.ideal": "ideal"}
# bench_evaluate's case for a row: (model, flux) of the rows with the normal given and no shadow.
MODEL_ROWS = {"constant flux, n given, no shadow": "constant", "  Knocke flux instead": "knocke"}


def cxx_cpu_ns(binary, pattern, reps):
    """CPU time per iteration [ns] of each C++ benchmark, one list of repetitions per name."""
    out = subprocess.run(
        [binary, f"--benchmark_filter={pattern}", f"--benchmark_repetitions={reps}", "--benchmark_format=json"],
        check=True, capture_output=True, text=True).stdout
    runs = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("run_type") != "aggregate":
            scale = {"ns": 1.0, "us": 1e3, "ms": 1e6}[b["time_unit"]]
            runs.setdefault(b["run_name"], []).append(b["cpu_time"] * scale)
    return runs


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=100_000)
    ap.add_argument("--reps", type=int, default=7)
    ap.add_argument("--cxx-bench", help="folder of bench_radiation and bench_evaluate: print ratios to their medians")
    a = ap.parse_args()
    t, r, v, nh = states(a.n)
    def references():
        if not a.cxx_bench:
            return {}
        runs = cxx_cpu_ns(f"{a.cxx_bench}/bench_radiation", "^BM_Spherical(Optical|Ideal)Prp$", a.reps)
        runs.update(cxx_cpu_ns(f"{a.cxx_bench}/bench_evaluate", "BM_EvaluateOneState", a.reps))
        return runs

    before = references()
    results = []
    for model in ("prp.spherical.optical", "prp.spherical.ideal"):
        rows = [
            ("constant flux, n given, no shadow", scenario(model), nh, False),
            ("  + host shadow function", scenario(model, shadow="conical"), nh, False),
            ("  + diagnostics", scenario(model), nh, True),
            ("  Knocke flux instead", scenario(model, flux="knocke"), nh, False),
            ("  orbit-raising law decides n", scenario(model), None, False),
        ]
        for label, sc, normals, diag in rows:
            results.append((model, label, per_state_ns(sc, t, r, v, normals, a.reps, diag)))
    after = references()
    ref = {k: statistics.median(before[k] + after[k]) for k in before}
    for k, ns in ref.items():
        print(f"C++ {k}: median {ns:.1f} ns CPU ({2 * a.reps} repetitions, before and after)")
    print(f"N = {a.n}, median of {a.reps} calls, CPU ns per state"
          + (", x model (10^5 states), x model (in cache), x math" if ref else ""))
    for model, label, ns in results:
        cols = ""
        if ref:
            flux = MODEL_ROWS.get(label)
            m = ref.get(f"BM_EvaluateOneState/{SHORT[model]}_{flux}") if flux else None
            c = ref.get(f"BM_EvaluateOneStateInCache/{SHORT[model]}_{flux}") if flux else None
            cols = "".join(f"{ns / x:9.2f}x" if x else " " * 10 for x in (m, c))
            cols += f"{ns / ref[MATH_BENCHMARK[model]]:9.2f}x"
        print(f"{model:24s} {label:36s} {ns:8.1f} {cols}")

if __name__ == "__main__":
    main()
