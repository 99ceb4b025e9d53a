"""sailforce.evaluate against `sailprop eval --json`, and batches against single evaluations."""

import numpy as np
import pytest

import sailforce
from conftest import sailprop_json, short_scenario


def test_evaluate_equals_cli_eval_at_the_initial_state(scenario_file):
    cli = sailprop_json("eval", scenario_file, "--json")
    sc = sailforce.Scenario.load(scenario_file)
    r0, v0 = sc.initial_state
    # The same initial state as the CLI's (it prints km, so compare within rounding of the /1e3).
    np.testing.assert_allclose(r0 / 1e3, cli["position_gcrf_km"], rtol=1e-15)
    np.testing.assert_allclose(v0 / 1e3, cli["velocity_gcrf_km_s"], rtol=1e-15)
    ev = sailforce.evaluate(sc, 0.0, r0, v_gcrf_mps=v0)
    assert ev.attitude_law == cli["attitude_law"]
    assert list(ev) == [m["model"] for m in cli["models"]]
    assert ev.sail_normal_gcrf[0].tolist() == cli["sail_normal_gcrf"]
    assert ev.sun_fraction[0] == cli["sun_fraction"] and bool(ev.sunlit[0]) == cli["sunlit"]
    for m in cli["models"]:
        name = m["model"]
        assert ev[name].shape == (1, 3)
        assert ev[name][0].tolist() == m["acceleration_gcrf_mps2"], name  # exact
        diag = ev.diagnostics[name]
        assert set(diag) == set(m["diagnostics"]), name
        for key, want in m["diagnostics"].items():
            got = diag[key][0]
            if isinstance(want, str):
                assert got == want, (name, key)
            else:
                assert np.asarray(got).tolist() == want, (name, key)
    assert ev.total[0].tolist() == pytest.approx(cli["total_acceleration_gcrf_mps2"], rel=1e-15)


def states(sc, n, seed=7):
    """N states on and off the initial orbit over two days, sail normals and velocities."""
    rng = np.random.default_rng(seed)
    r0, v0 = sc.initial_state
    # Pairs of equal times: evaluate reuses the Sun and Earth rotation while t repeats.
    t = np.repeat(np.sort(rng.uniform(-3600.0, 2 * 86400.0, (n + 1) // 2)), 2)[:n]
    r = r0 * rng.uniform(1.0, 1.3, (n, 1)) + rng.normal(0, 1e5, (n, 3))
    v = v0 + rng.normal(0, 300.0, (n, 3))
    nh = rng.normal(size=(n, 3))
    nh /= np.linalg.norm(nh, axis=1, keepdims=True)
    return t, r, v, nh


@pytest.mark.parametrize("given_normal", [False, True])
def test_a_batch_equals_a_loop_of_single_evaluations(scenario_file, given_normal):
    sc = sailforce.Scenario.load(scenario_file)
    t, r, v, nh = states(sc, 40)
    nh = nh if given_normal else None
    batch = sailforce.evaluate(sc, t, r, nh, v_gcrf_mps=v)
    assert batch.attitude_law == ("given" if given_normal else "orbit-raising")
    for i in range(len(t)):
        one = sailforce.evaluate(sc, t[i], r[i], None if nh is None else nh[i], v_gcrf_mps=v[i])
        for name in batch:
            np.testing.assert_array_equal(batch[name][i], one[name][0], err_msg=f"{name} state {i}")
            for key, col in batch.diagnostics[name].items():
                np.testing.assert_array_equal(col[i], one.diagnostics[name][key][0], err_msg=f"{name} {key}")
        np.testing.assert_array_equal(batch.sail_normal_gcrf[i], one.sail_normal_gcrf[0])


def test_a_given_normal_gives_what_the_law_gives_with_that_normal(scenario_file):
    sc = sailforce.Scenario.load(scenario_file)
    t, r, v, _ = states(sc, 25, seed=3)
    by_law = sailforce.evaluate(sc, t, r, v_gcrf_mps=v)
    given = sailforce.evaluate(sc, t, r, by_law.sail_normal_gcrf, v_gcrf_mps=v)
    for name in by_law:
        np.testing.assert_array_equal(given[name], by_law[name], err_msg=name)


def test_the_default_velocity_is_circular_in_the_orbit_plane(scenario_file):
    sc = sailforce.Scenario.load(scenario_file)
    r0, v0 = sc.initial_state  # the scenario's orbit is circular
    a = sailforce.evaluate(sc, 0.0, r0)
    b = sailforce.evaluate(sc, 0.0, r0, v_gcrf_mps=v0)
    np.testing.assert_allclose(a.sail_normal_gcrf, b.sail_normal_gcrf, atol=1e-12)


def test_diagnostics_can_be_skipped(scenario_file):
    sc = sailforce.Scenario.load(scenario_file)
    t, r, v, nh = states(sc, 5)
    with_d = sailforce.evaluate(sc, t, r, nh, v_gcrf_mps=v)
    without = sailforce.evaluate(sc, t, r, nh, v_gcrf_mps=v, diagnostics=False)
    assert all(d == {} for d in without.diagnostics.values())
    assert with_d.diagnostics["prp.spherical.optical"]["pca_rad"].shape == (5,)
    assert with_d.diagnostics["prp.spherical.optical"]["a_normal_gcrf_mps2"].shape == (5, 3)
    for name in with_d:
        np.testing.assert_array_equal(with_d[name], without[name])


def test_bad_shapes_and_times_raise(scenario_file):
    sc = sailforce.Scenario.load(scenario_file)
    r0, v0 = sc.initial_state
    with pytest.raises(ValueError):
        sailforce.evaluate(sc, [0.0, 1.0, 2.0], np.tile(r0, (2, 1)))
    with pytest.raises(ValueError):
        sailforce.evaluate(sc, 0.0, r0[:2])
    with pytest.raises(ValueError, match="-86400"):
        sailforce.evaluate(sc, -2 * 86400.0, r0, v_gcrf_mps=v0)
    with pytest.raises(ValueError, match="unit"):
        sailforce.evaluate(sc, 0.0, r0, [0.0, 0.0, 2.0], v_gcrf_mps=v0)


def test_a_bad_normal_late_in_a_batch_raises(scenario_file):
    # Normals are checked as the loop reads them: one off by 1e-5 at the last state, or a NaN
    # in the middle, still fails the whole call.
    sc = sailforce.Scenario.load(scenario_file)
    t, r, v, nh = states(sc, 50, seed=5)
    for i, bad in ((49, nh[49] * (1.0 + 1e-5)), (20, np.array([np.nan, 0.0, 1.0]))):
        n2 = nh.copy()
        n2[i] = bad
        with pytest.raises(ValueError, match="unit"):
            sailforce.evaluate(sc, t, r, n2, v_gcrf_mps=v)
    sailforce.evaluate(sc, t, r, nh * (1.0 + 0.9e-6), v_gcrf_mps=v)  # within 1e-6: accepted


def test_total_is_the_sum_and_sunlit_a_bool_array(scenario_file):
    sc = sailforce.Scenario.load(scenario_file)
    t, r, v, nh = states(sc, 40, seed=9)
    ev = sailforce.evaluate(sc, t, r, nh, v_gcrf_mps=v, diagnostics=False)
    by_hand = np.zeros((40, 3))
    for name in ev:
        by_hand = by_hand + ev[name]
    np.testing.assert_array_equal(ev.total, by_hand)
    assert ev.sunlit.dtype == np.bool_ and ev.sunlit.shape == (40,)
    # A ring of equatorial states at 7000 km crosses the Earth's shadow (the Sun within 23.5° of
    # the equator): full Sun is sunlit and umbra is not, whichever penumbra boundary the shadow
    # event uses.
    th = np.radians(np.arange(0.0, 360.0, 2.0))
    ring = 7.0e6 * np.stack([np.cos(th), np.sin(th), np.zeros_like(th)], axis=1)
    ev = sailforce.evaluate(sc, 0.0, ring, [0.0, 0.0, 1.0], diagnostics=False)
    assert ev.sunlit.dtype == np.bool_
    assert (ev.sun_fraction == 0.0).any() and (ev.sun_fraction == 1.0).any()
    assert ev.sunlit[ev.sun_fraction == 1.0].all() and not ev.sunlit[ev.sun_fraction == 0.0].any()


def test_results_stay_valid_after_later_calls(scenario_file):
    # The result arrays come from recycled memory: a result the caller keeps must not be
    # overwritten by the next call, dropped ones are reused.
    sc = sailforce.Scenario.load(scenario_file)
    t, r, v, nh = states(sc, 300, seed=11)
    kept = sailforce.evaluate(sc, t, r, nh, v_gcrf_mps=v, diagnostics=False)
    copies = {name: kept[name].copy() for name in kept}
    normal = kept.sail_normal_gcrf.copy()
    for seed in range(5):
        t2, r2, v2, nh2 = states(sc, 300, seed=100 + seed)
        other = sailforce.evaluate(sc, t2, r2, nh2, v_gcrf_mps=v2, diagnostics=False)
        for name in kept:
            assert not np.shares_memory(kept[name], other[name])
        del other
    for name in kept:
        np.testing.assert_array_equal(kept[name], copies[name], err_msg=name)
    np.testing.assert_array_equal(kept.sail_normal_gcrf, normal)


def test_a_given_normal_is_used_as_given_in_every_direction(scenario_file):
    # Normals along the axes, near ±GCRF z (where the body frame about n̂ switches sign) and
    # random: the context's normal is the given one, bit for bit.
    sc = sailforce.Scenario.load(scenario_file)
    t, r, v, nh = states(sc, 12, seed=5)
    special = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, -1], [0.0, 1e-9, -1.0],
                        [1e-12, 0.0, 1.0], [0.0998749217771909, 0.0, -0.995]])
    nh[: len(special)] = special / np.linalg.norm(special, axis=1, keepdims=True)
    ev = sailforce.evaluate(sc, t, r, nh, v_gcrf_mps=v, diagnostics=False)
    np.testing.assert_array_equal(ev.sail_normal_gcrf, nh)
    for name in ev:
        assert np.all(np.isfinite(ev[name])), name
