"""A small sweep (2 LTANs x 1 date x 2 laws x 3 analytic PRP models, 1 day each) run from Python
into pandas: the paper's relative error (Eq. 32) of the ideal model and of neglecting PRP, against
the optical model as the reference.

    PYTHONPATH=build/python python3 examples/python/sweep_to_pandas.py [--jobs 2] [-o DIR]
"""

import argparse
import tempfile
from pathlib import Path

import pandas as pd

import sailforce

HERE = Path(__file__).resolve().parent
BASE = HERE.parents[1] / "share" / "scenarios" / "acs3-paper-base.toml"

SWEEP = """
name = "python-example"
base_scenario = "{base}"
reference = "optical"

[grid]
ltan_h = [6.0, 12.0]
start_utc = ["2023-01-15T00:00:00"]
laws = ["orbit-raising", "inclination-change"]

[models.optical]
model = "prp.spherical.optical"

[models.ideal]
model = "prp.spherical.ideal"

[models.none]

[propagation]
duration_days = 1.0
rel_tol = 1e-10
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--jobs", type=int, default=None)
    ap.add_argument("-o", "--output", default=None, help="keep the sweep's files here")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        sweep_file = Path(tmp) / "sweep.toml"
        sweep_file.write_text(SWEEP.format(base=BASE.as_posix()))
        result = sailforce.sweep(sweep_file, jobs=args.jobs, output_dir=args.output)

    errors = pd.DataFrame(result)
    cases = pd.DataFrame(result.cases)
    print(f"{result.done_now} cases in {result.wall_time_s:.1f} s\n")
    table = errors[errors.model != result.reference].pivot_table(
        index=["law", "ltan_h"], columns="model", values="eps_rel_percent"
    )
    print("eps_rel [%] against the optical model:\n" + table.round(4).to_string() + "\n")
    print("mean run time per case [s]:\n" + cases.groupby("model")["run_time_s"].mean().round(3).to_string())


if __name__ == "__main__":
    main()
