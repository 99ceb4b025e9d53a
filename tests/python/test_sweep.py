"""sailforce.sweep against `sailprop sweep`: the same errors table."""

import pytest

import sailforce
from conftest import SHARE, sailprop
from sailforce import read_csv_columns

TINY = """
name = "tiny-python"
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
duration_days = 0.1
rel_tol = 1e-9
"""


@pytest.fixture
def sweep_file(tmp_path):
    path = tmp_path / "tiny.toml"
    path.write_text(TINY.format(base=(SHARE / "scenarios" / "acs3-paper-base.toml").as_posix()))
    return path


def test_sweep_equals_the_cli_sweep(sweep_file, tmp_path):
    sailprop("sweep", sweep_file, "-o", tmp_path / "cli", "--jobs", "2")
    cli = read_csv_columns(tmp_path / "cli" / "errors.csv")
    res = sailforce.sweep(sweep_file, jobs=2)
    assert res.output_dir is None and res.total == 12 and res.failed == 0
    assert list(res) == list(cli)
    for col in cli:
        assert res[col].tolist() == cli[col].tolist(), col
    assert len(res["eps_rel"]) == 2 * 2 * 3
    assert set(res.cases["status"].tolist()) == {"completed"}


def test_sweep_keeps_its_files_in_output_dir_and_feeds_pandas(sweep_file, tmp_path):
    pd = pytest.importorskip("pandas")
    out = tmp_path / "py"
    res = sailforce.sweep(sweep_file, jobs=1, output_dir=out)
    assert res.output_dir == str(out) and (out / "errors.csv").is_file() and (out / "cases.jsonl").is_file()
    df = pd.DataFrame(res)
    assert df.shape == (12, 10)
    assert df["eps_rel_percent"].dtype.kind == "f"
    assert (df[df.model == "optical"]["eps_rel"] == 0).all()  # the reference against itself
    with pytest.raises(RuntimeError):  # results there already: refused without resume, as the CLI
        sailforce.sweep(sweep_file, output_dir=out)
    again = sailforce.sweep(sweep_file, output_dir=out, resume=True)
    assert again.done_before == 12 and again.done_now == 0
