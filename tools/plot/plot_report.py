#!/usr/bin/python3
"""Figures for a batch folder written by `lwm batch` / `lwm report`:
success per task and pipeline grouped by family (the paper's Fig. 3), and, where units have a
learner, learning curves (success and episode length) with a band over seeds (Fig. 5/6)."""
import csv
import glob
import json
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def success_figure(folder, rows):
    tasks = sorted({r["task"] for r in rows}, key=lambda t: (t.split("/")[0], t))
    pipelines = sorted({r["pipeline"] for r in rows})
    by = {(r["task"], r["pipeline"]): r for r in rows}
    width = 0.8 / max(1, len(pipelines))
    fig, ax = plt.subplots(figsize=(max(6, 0.6 * len(tasks) * max(1, len(pipelines)) + 2), 4.5))
    for k, p in enumerate(pipelines):
        xs, ys, es = [], [], []
        for i, t in enumerate(tasks):
            r = by.get((t, p))
            if r is None:
                continue
            xs.append(i + (k - (len(pipelines) - 1) / 2) * width)
            ys.append(100 * float(r["success_mean"]))
            es.append(100 * float(r["success_std"]))
        ax.bar(xs, ys, width, yerr=es, capsize=2, label=p)
    families = [t.split("/")[0] for t in tasks]
    for i in range(1, len(tasks)):
        if families[i] != families[i - 1]:
            ax.axvline(i - 0.5, color="k", lw=0.6)
    ax.set_xticks(range(len(tasks)))
    ax.set_xticklabels([t.split("/")[1] for t in tasks], rotation=45, ha="right")
    ax.set_ylabel("success (%), mean ± std over seeds")
    ax.set_ylim(0, 105)
    ax.set_title("success per task and pipeline (families separated by lines)")
    ax.legend()
    fig.tight_layout()
    out = os.path.join(folder, "success.png")
    fig.savefig(out, dpi=110)
    print("figure:", out)


def curves_figure(folder):
    """Success and mean episode length against environment steps, one column per task: learning
    units as mean over seeds with a min-max band; units without a learner (the planner, lwm) as a
    dashed line at their mean over seeds, for comparison (the paper's Fig. 5/6)."""
    curves = defaultdict(list)  # (task, pipeline) -> [[(steps, success, length)]]
    flat = defaultdict(list)  # (task, pipeline) -> [(success, length)]
    for path in glob.glob(os.path.join(folder, "**", "result.json"), recursive=True):
        with open(path) as f:
            r = json.load(f)
        key = (r["unit"]["task"], r["unit"]["pipeline"])
        learning = r.get("learning")
        if learning and learning.get("curve"):
            curves[key].append([(c["env_steps"], c["success_rate"], c["mean_length"]) for c in learning["curve"]])
        else:
            flat[key].append((r["summary"]["success_rate"], r["summary"]["mean_length"]))
    if not curves:
        return
    tasks = sorted({t for t, _ in curves})
    fig, axes = plt.subplots(2, len(tasks), figsize=(4.5 * len(tasks), 7.2), squeeze=False)
    pipelines = sorted({p for _, p in curves} | {p for _, p in flat})
    colors = {p: f"C{i}" for i, p in enumerate(pipelines)}  # one colour per pipeline in every panel
    for col, task in enumerate(tasks):
        top, bottom = axes[0][col], axes[1][col]
        for (t, p), runs in sorted(curves.items()):
            if t != task:
                continue
            n = min(len(c) for c in runs)
            steps = [runs[0][i][0] for i in range(n)]
            for ax, k, scale in ((top, 1, 100), (bottom, 2, 1)):
                vals = [[c[i][k] * scale for c in runs] for i in range(n)]
                mean = [sum(v) / len(v) for v in vals]
                ax.plot(steps, mean, label=f"{p} ({len(runs)} seeds)", color=colors[p])
                ax.fill_between(steps, [min(v) for v in vals], [max(v) for v in vals], alpha=0.2, color=colors[p])
        for (t, p), units in sorted(flat.items()):
            if t != task:
                continue
            for ax, k, scale in ((top, 0, 100), (bottom, 1, 1)):
                m = sum(u[k] for u in units) / len(units) * scale
                ax.axhline(m, ls="--", label=f"{p} ({len(units)} seeds)", color=colors[p])
        top.set_title(task)
        top.set_ylabel("success (%)")
        top.set_ylim(0, 105)
        top.legend(fontsize=8)
        bottom.set_xlabel("environment steps (planner demonstrations included)")
        bottom.set_ylabel("mean episode length (steps, log scale)")
        bottom.set_yscale("log")  # planner-length episodes (tens of steps) and horizon-long ones (500)
        bottom.legend(fontsize=8)
    fig.tight_layout()
    out = os.path.join(folder, "curves.png")
    fig.savefig(out, dpi=100)
    print("figure:", out)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_report.py BATCH_FOLDER")
    folder = sys.argv[1]
    with open(os.path.join(folder, "report.csv")) as f:
        rows = list(csv.DictReader(f))
    if rows:
        success_figure(folder, rows)
    curves_figure(folder)


if __name__ == "__main__":
    main()
