"""The optical (paper Eq. 18) and the ideal planetary radiation pressure on the ACS3 sail over a
grid of pitch angles and altitudes, evaluated in one call each, plotted with matplotlib.

    PYTHONPATH=build/python python3 examples/python/prp_pitch_altitude.py [-o prp.png]

The pitch angle is the angle between the sail normal and the local vertical (zenith), turned
towards the velocity: 0 deg = the normal along r (the sail face-on to the Earth below), 90 deg =
the sail edge-on to the Earth, 180 deg = face-on again with the other face. Both models use Knocke's flux at the epoch; the sail sits over
the equator on a polar orbit's ascending node at each altitude.
"""

import argparse

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt
import numpy as np

import sailforce

SCENARIO = {
    "name": "prp-grid",
    "epoch": {"utc": "2023-01-15T00:00:00"},
    "orbit": {"altitude_km": 715.0, "inclination_deg": 90.0, "raan_deg": 0.0},
    "spacecraft": {"characteristic_acceleration_mm_s2": 0.045, "optics": "acs3"},
    "attitude": {"law": "sun-pointing"},  # unused: every state gets its own sail normal
    "forces": [
        {"model": "prp.spherical.optical", "flux": "knocke"},
        {"model": "prp.spherical.ideal", "flux": "knocke"},
    ],
    "propagation": {"duration_days": 1.0},
}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-o", "--output", default="prp_pitch_altitude.png")
    args = ap.parse_args()

    sc = sailforce.Scenario.from_dict(SCENARIO)
    pitch_deg = np.linspace(0.0, 180.0, 181)
    altitude_km = np.linspace(300.0, 2000.0, 69)
    P, H = np.meshgrid(pitch_deg, altitude_km)  # (n_alt, n_pitch)
    p, h = np.radians(P.ravel()), H.ravel()

    # Position over the equator on the x axis, velocity along +z (polar orbit), normal in the
    # x-z plane at the pitch angle from zenith towards the velocity.
    r_m = (sailforce.EARTH_RADIUS_M + h[:, None] * 1e3) * np.array([1.0, 0.0, 0.0])
    v = np.sqrt(sailforce.EARTH_MU_M3PS2 / np.linalg.norm(r_m, axis=1))
    v_mps = v[:, None] * np.array([0.0, 0.0, 1.0])
    n_hat = np.stack([np.cos(p), np.zeros_like(p), np.sin(p)], axis=1)

    ev = sailforce.evaluate(sc, 0.0, r_m, n_hat, v_gcrf_mps=v_mps, diagnostics=False)
    shape = P.shape
    optical = np.linalg.norm(ev["prp.spherical.optical"], axis=1).reshape(shape) * 1e6  # um/s^2
    ideal = np.linalg.norm(ev["prp.spherical.ideal"], axis=1).reshape(shape) * 1e6

    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2), constrained_layout=True)
    vmax = max(optical.max(), ideal.max())
    for ax, z, title in ((axes[0], optical, "optical (Eq. 18)"), (axes[1], ideal, "ideal")):
        im = ax.pcolormesh(P, H, z, shading="auto", vmin=0.0, vmax=vmax, cmap="viridis")
        ax.set_title(f"|a| PRP, {title}")
        ax.set_xlabel("pitch angle from zenith [deg]")
        ax.set_ylabel("altitude [km]")
    fig.colorbar(im, ax=axes[:2], label="|a| [µm/s²]")
    for alt in (300.0, 715.0, 2000.0):
        i = int(np.argmin(np.abs(altitude_km - alt)))
        axes[2].plot(pitch_deg, optical[i], label=f"optical, {altitude_km[i]:.0f} km")
        axes[2].plot(pitch_deg, ideal[i], "--", color=axes[2].lines[-1].get_color(), label=f"ideal, {altitude_km[i]:.0f} km")
    axes[2].set_xlabel("pitch angle from zenith [deg]")
    axes[2].set_ylabel("|a| [µm/s²]")
    axes[2].legend(fontsize=8)
    axes[2].set_title("cuts at three altitudes")
    fig.savefig(args.output, dpi=120)
    print(f"{P.size} states in one call; wrote {args.output}")


if __name__ == "__main__":
    main()
