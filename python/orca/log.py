"""Per-cycle logs: reading, summarising and plotting the CSV files
orca.runtime.CycleRecorder writes (`orca sim --log FILE`), or any program
writes in the same columns (a robot's own loop, say):

    time, return_code, command_source, levels, qp_variables, qp_constraints,
    qp_iterations, qp_solve_time,
    task.<name>.weight, task.<name>.residual, ...
    wrench.<name>.fx ... wrench.<name>.tz, ...
    tau.<joint>, ...

Only `time` is required; the summary and the plots use the columns present.
pandas reads the same files: pandas.read_csv(path).
"""

import csv
from pathlib import Path

import numpy as np

from . import _orca


class Log:
    """The columns of a log, each a numpy array (one entry per cycle)."""

    def __init__(self, columns):
        self.columns = columns

    @classmethod
    def read(cls, path):
        """Reads a CSV log; RuntimeError naming the file for one that is not a log."""
        path = Path(path)
        with path.open(newline="") as file:
            rows = list(csv.reader(file))
        if not rows or "time" not in rows[0]:
            raise RuntimeError(f"{path}: not a log, expected a CSV file whose first line names a 'time' column")
        header, body = rows[0], rows[1:]
        try:
            values = np.array([[float(v) for v in row] for row in body], dtype=float).reshape(len(body), len(header))
        except ValueError as error:
            raise RuntimeError(f"{path}: every line after the header must hold {len(header)} numbers ({error})")
        return cls({name: values[:, i] for i, name in enumerate(header)})

    def __getitem__(self, name):
        return self.columns[name]

    def __contains__(self, name):
        return name in self.columns

    def __len__(self):
        return len(self.columns["time"])

    def names(self, prefix, suffix=""):
        """The middle parts of the columns '<prefix>.<name><suffix>': task names, wrench owners, joints."""
        names = []
        for column in self.columns:
            if column.startswith(prefix + ".") and column.endswith(suffix):
                name = column[len(prefix) + 1:len(column) - len(suffix)] if suffix else column[len(prefix) + 1:]
                if name not in names:
                    names.append(name)
        return names

    def tasks(self):
        return self.names("task", ".residual")

    def wrenches(self):
        return self.names("wrench", ".fz")

    def joints(self):
        return self.names("tau")


def _return_code_name(code):
    try:
        return _orca.optim.ReturnCode(int(code)).name
    except (ValueError, TypeError):
        return f"code {int(code)}"


def summary(log):
    """Lines of text: the cycles, the failures by return code, the solver's
    figures, each task's residual, each wrench's normal force, the torques."""
    time = log["time"]
    lines = [f"{len(log)} cycles, t = {time[0]:.3f} .. {time[-1]:.3f} s" if len(log) else "0 cycles"]
    if not len(log):
        return lines
    if "return_code" in log:
        codes = log["return_code"].astype(int)
        failed = codes != 0
        lines.append(f"failed cycles: {int(failed.sum())}")
        for code in sorted(set(codes[failed])):
            first = time[codes == code][0]
            lines.append(f"  {_return_code_name(code)}: {int((codes == code).sum())} (first at t = {first:.3f} s)")
    if "qp_solve_time" in log:
        solve = log["qp_solve_time"] * 1e6
        lines.append(f"QP solve time: median {np.median(solve):.1f} us, p99 {np.percentile(solve, 99):.1f} us, "
                     f"max {solve.max():.1f} us")
    if "qp_iterations" in log:
        lines.append(f"QP iterations: median {np.median(log['qp_iterations']):.0f}, "
                     f"max {log['qp_iterations'].max():.0f}")
    if "qp_variables" in log:
        lines.append(f"QP size: {log['qp_variables'].min():.0f} to {log['qp_variables'].max():.0f} variables, "
                     f"{log['qp_constraints'].min():.0f} to {log['qp_constraints'].max():.0f} rows")
    for task in log.tasks():
        residual = log[f"task.{task}.residual"]
        weight = log[f"task.{task}.weight"] if f"task.{task}.weight" in log else None
        active = weight > 0 if weight is not None else np.ones(len(log), bool)
        if not active.any():
            lines.append(f"task {task}: never active")
            continue
        lines.append(f"task {task}: residual median {np.nanmedian(residual[active]):.4g}, "
                     f"max {np.nanmax(residual[active]):.4g} (while active, {int(active.sum())} cycles)")
    for owner in log.wrenches():
        fz = log[f"wrench.{owner}.fz"]
        lines.append(f"wrench {owner}: fz {np.nanmin(fz):.1f} to {np.nanmax(fz):.1f} N")
    joints = log.joints()
    if joints:
        tau = np.column_stack([log[f"tau.{j}"] for j in joints])
        j = int(np.argmax(np.abs(tau).max(axis=0)))
        steps = np.abs(np.diff(tau, axis=0)).max() if len(log) > 1 else 0.0
        lines.append(f"largest torque {np.abs(tau).max():.2f} (joint {joints[j]}), "
                     f"largest change in one cycle {steps:.3f}")
    return lines


def plot(log, tasks=(), out=None):
    """A figure of the log: the residuals of `tasks` (every task if none), the
    torques, and the solver's time and iterations. Written to `out` (a PNG
    path); returns it."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    unknown = [t for t in tasks if t not in log.tasks()]
    if unknown:
        raise RuntimeError(f"no task {', '.join(unknown)} in the log (it has: {', '.join(log.tasks()) or 'none'})")
    tasks = list(tasks) or log.tasks()
    time = log["time"]
    panels = [p for p in ("tasks", "torques", "solver")
              if (p == "tasks" and tasks) or (p == "torques" and log.joints())
              or (p == "solver" and "qp_solve_time" in log)]
    fig, axes = plt.subplots(len(panels) or 1, 1, figsize=(10, 3 * max(1, len(panels))), sharex=True, squeeze=False)
    for ax, panel in zip(axes[:, 0], panels):
        if panel == "tasks":
            for task in tasks:
                residual = np.maximum(log[f"task.{task}.residual"], 1e-16)
                if f"task.{task}.weight" in log:  # drawn while the task is active only
                    residual = np.where(log[f"task.{task}.weight"] > 0, residual, np.nan)
                ax.semilogy(time, residual, label=task)
            ax.set_ylabel("residual ||E x + f|| (while active)")
            ax.legend(fontsize="small", ncol=4)
        elif panel == "torques":
            for joint in log.joints():
                ax.plot(time, log[f"tau.{joint}"], linewidth=0.8)
            ax.set_ylabel("torque command")
        else:
            ax.plot(time, log["qp_solve_time"] * 1e6, label="solve time (us)")
            if "qp_iterations" in log:
                ax.plot(time, log["qp_iterations"], label="iterations")
            if "return_code" in log and (log["return_code"] != 0).any():
                failed = log["return_code"] != 0
                ax.plot(time[failed], np.zeros(failed.sum()), "rx", label="failed cycle")
            ax.legend(fontsize="small")
    axes[-1, 0].set_xlabel("time (s)")
    fig.tight_layout()
    out = Path(out) if out is not None else Path("log.png")
    fig.savefig(out, dpi=100)
    plt.close(fig)
    return out
