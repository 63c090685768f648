"""PNG plots of a scenario run (matplotlib, no display needed)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def write_plots(result, directory):
    """Writes tracking.png, torques.png, collisions.png (with collision constraints or their world) and
    controller_time.png; returns their paths."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    paths = []

    fig, (ax_p, ax_r) = plt.subplots(2, 1, sharex=True, figsize=(8, 5))
    for i, name in enumerate(result.task_names):
        ax_p.plot(result.time, 1e3 * result.position_error[:, i], label=name)
        ax_r.plot(result.time, result.orientation_error[:, i], label=name)
    ax_p.set_ylabel("position error [mm]")
    ax_r.set_ylabel("orientation error [rad]")
    ax_r.set_xlabel("time [s]")
    ax_p.set_title("Cartesian task tracking (servo error)")
    if result.task_names:
        ax_p.legend(loc="upper right")
    paths.append(_save(fig, directory / "tracking.png"))

    fig, ax = plt.subplots(figsize=(8, 4))
    limit = np.where(np.isfinite(result.torque_limit), result.torque_limit, np.nan)
    ratio = result.torque / limit
    for j in range(ratio.shape[1]):
        ax.plot(result.time, ratio[:, j], linewidth=0.8, label=f"joint {j}")
    ax.axhline(1.0, color="red", linestyle="--", linewidth=1)
    ax.axhline(-1.0, color="red", linestyle="--", linewidth=1)
    ax.set_ylim(-1.1, 1.1)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("torque / limit")
    ax.set_title("Joint torques against their limits")
    ax.legend(loc="upper right", fontsize="x-small", ncol=3)
    paths.append(_save(fig, directory / "torques.png"))

    if result.collision_distance is not None:
        fig, ax = plt.subplots(figsize=(8, 4))
        shown = lambda d: np.where(np.isfinite(d), 1e3 * d, np.nan)  # noqa: E731
        ax.plot(result.time, shown(result.collision_distance), label="MuJoCo (robot to obstacles, checked links)")
        ax.plot(result.time, shown(result.constraint_distance), "--", label="the constraints' closest pair")
        if result.collision_margin is not None:
            ax.axhline(1e3 * result.collision_margin, color="red", linestyle=":", label="minimum distance set")
        ax.set_xlabel("time [s]")
        ax.set_ylabel("smallest distance [mm]")
        ax.set_title("Collision avoidance")
        ax.legend(loc="upper right")
        paths.append(_save(fig, directory / "collisions.png"))

    fig, ax = plt.subplots(figsize=(8, 4))
    times_us = 1e6 * result.controller_time
    ax.hist(times_us, bins=100, range=(0, np.percentile(times_us, 99.5)))
    ax.axvline(np.median(times_us), color="black", label=f"median {np.median(times_us):.0f} us")
    ax.axvline(np.percentile(times_us, 99), color="red", label=f"p99 {np.percentile(times_us, 99):.0f} us")
    ax.set_xlabel("controller time per cycle [us] (state in to torque out, from Python)")
    ax.set_ylabel("cycles")
    ax.legend()
    paths.append(_save(fig, directory / "controller_time.png"))
    return paths


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path
