#!/usr/bin/python3
"""Figures for a batch folder written by `lwm batch` / `lwm report`:
success per task and pipeline grouped by family (the paper's Fig. 3: success.png), mean return
and length of the planner against LWM-DPO (Fig. 6a: reward-length.png), and, where units have a
learner, learning curves with a band over seeds (Fig. 6b: curves.png) and the x-z paths of the
planner and the learned policies from one start (Fig. 4/5: paths.png)."""
import csv
import glob
import json
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402


def save(fig, folder, name, dpi):
    fig.tight_layout(rect=(0, 0, 1, 0.96))  # room for the suptitle
    out = os.path.join(folder, name)
    fig.savefig(out, dpi=dpi)
    print("figure:", out)


def grid(n, columns):
    """(rows, columns) of a grid for n panels at most `columns` wide."""
    c = max(1, min(n, columns))
    return (n + c - 1) // c, c


def success_figure(folder, rows):
    """Success after the budget per task and pipeline, one row of bars per family, with the
    family's mean over its tasks at the right (the paper's Fig. 3)."""
    pipelines = sorted({r["pipeline"] for r in rows})
    colors = {p: f"C{i}" for i, p in enumerate(pipelines)}
    by = {(r["task"], r["pipeline"]): r for r in rows}
    order = {"metaworld": 0, "robosuite": 1, "kitchen": 2}  # the paper's order; other families after
    families = sorted({r["task"].split("/")[0] for r in rows}, key=lambda f: (order.get(f, 3), f))
    widest = max(len({r["task"] for r in rows if r["task"].startswith(f + "/")}) for f in families)
    fig, axes = plt.subplots(len(families), 1, figsize=(max(7, 0.75 * (widest + 1) * max(1, len(pipelines)) / 2 + 2),
                                                         3.3 * len(families)), squeeze=False)
    width = 0.8 / max(1, len(pipelines))
    for ax, family in zip(axes[:, 0], families):
        tasks = sorted({r["task"] for r in rows if r["task"].startswith(family + "/")})
        for k, p in enumerate(pipelines):
            xs, ys, es, means = [], [], [], []
            for i, t in enumerate(tasks):
                r = by.get((t, p))
                if r is None:
                    continue
                xs.append(i + (k - (len(pipelines) - 1) / 2) * width)
                ys.append(100 * float(r["success_mean"]))
                es.append(100 * float(r["success_std"]))
                means.append(ys[-1])
            if means:  # the family's mean over the tasks this pipeline has
                xs.append(len(tasks) + 0.5 + (k - (len(pipelines) - 1) / 2) * width)
                ys.append(sum(means) / len(means))
                es.append(0)
            ax.bar(xs, ys, width, yerr=es, capsize=2, color=colors[p])
        ax.axvline(len(tasks) - 0.25, color="k", lw=0.6)
        ax.set_xticks(list(range(len(tasks))) + [len(tasks) + 0.5])
        ax.set_xticklabels([t.split("/")[1] for t in tasks] + ["mean"], rotation=35, ha="right", fontsize=8)
        ax.set_ylabel("success (%)")
        ax.set_ylim(0, 105)
        ax.set_xlim(-0.6, widest + 1.2)
        ax.set_title(family, fontsize=10, loc="left")
    fig.legend(handles=[Patch(color=colors[p], label=p) for p in pipelines], ncol=len(pipelines),
               loc="upper right", fontsize=8)
    fig.suptitle("success per task after the budget, mean ± std over seeds", fontsize=10)
    save(fig, folder, "success.png", 110)


def reward_length_figure(folder, rows):
    """Mean return and mean episode length per task, the planner (lwm) against the policies
    distilled from it, LWM-DPO and LWM-DPO+ (the paper's Fig. 6a); only tasks that have all of
    the pipelines shown."""
    by = {(r["task"], r["pipeline"]): r for r in rows}
    present = {r["pipeline"] for r in rows}
    pair = ["lwm"] + [p for p in ("lwm-dpo", "lwm-dpo-plus") if p in present]
    tasks = sorted(t for t in {r["task"] for r in rows} if all((t, p) in by for p in pair))
    if not tasks or len(pair) < 2:
        return
    width = 0.8 / len(pair)
    fig, axes = plt.subplots(2, 1, figsize=(max(7, 0.45 * len(tasks) + 2), 7), sharex=True)
    for ax, key, label in ((axes[0], "return", "mean return"), (axes[1], "length", "mean episode length (steps)")):
        for k, p in enumerate(pair):
            xs = [i + (k - (len(pair) - 1) / 2) * width for i in range(len(tasks))]
            ys = [float(by[(t, p)][key + "_mean"]) for t in tasks]
            es = [float(by[(t, p)][key + "_std"]) for t in tasks]
            ax.bar(xs, ys, width, yerr=es, capsize=2, label=p, color=f"C{k}")
        ax.set_ylabel(label)
        ax.legend(fontsize=8)
    axes[1].set_xticks(range(len(tasks)))
    axes[1].set_xticklabels(tasks, rotation=40, ha="right", fontsize=8)
    fig.suptitle("the planner (lwm) and the policies distilled from it, mean ± std over seeds", fontsize=10)
    save(fig, folder, "reward-length.png", 110)


def results(folder):
    for path in sorted(glob.glob(os.path.join(folder, "**", "result.json"), recursive=True)):
        with open(path) as f:
            yield json.load(f)


def paths_figure(folder):
    """x-z end-effector paths from one start per task (the first traced evaluation start of the
    lowest seed): the planner's sub-states, the planner executing them, and each learned policy
    (the paper's Fig. 4/5)."""
    traces = {}  # task -> seed -> pipeline -> trace
    for r in results(folder):
        for t in ((r.get("learning") or {}).get("traces") or [])[:1]:
            traces.setdefault(r["unit"]["task"], {}).setdefault(r["unit"]["seed"], {})[r["unit"]["pipeline"]] = t
    if not traces:
        return
    tasks = sorted(traces)
    pipelines = sorted({p for by_seed in traces.values() for by_p in by_seed.values() for p in by_p})
    colors = {p: f"C{i + 1}" for i, p in enumerate(pipelines)}
    nrows, ncols = grid(len(tasks), 6)
    fig, axes = plt.subplots(nrows, ncols, figsize=(3.6 * ncols, 3.4 * nrows), squeeze=False)
    for ax in axes.flat[len(tasks):]:
        ax.axis("off")
    for ax, task in zip(axes.flat, tasks):
        seed = min(traces[task])
        by_p = traces[task][seed]
        planner = next((t for t in by_p.values() if t["planned"]), None)
        if planner is not None:
            ax.plot([q[0] for q in planner["planned"]], [q[2] for q in planner["planned"]], "k--", lw=0.8, marker=".",
                    ms=3, label="planned sub-states")
            ax.plot([q[0] for q in planner["planner_path"]], [q[2] for q in planner["planner_path"]], color="0.55",
                    lw=2, label="planner (lwm) %s" % ("success" if planner["planner_success"] else "failure"))
        for p in pipelines:
            t = by_p.get(p)
            if t is None:
                continue
            ax.plot([q[0] for q in t["path"]], [q[2] for q in t["path"]], color=colors[p], lw=1.2,
                    label="%s %s" % (p, "success" if t["success"] else "failure"))
        start = next(iter(by_p.values()))["path"][0]
        ax.plot(start[0], start[2], "ko", ms=4)
        ax.set_title("%s (seed %s)" % (task, seed), fontsize=8)
        ax.set_xlabel("x (m)", fontsize=7)
        ax.set_ylabel("z (m)", fontsize=7)
        ax.tick_params(labelsize=6)
        ax.set_aspect("equal", adjustable="datalim")
        ax.legend(fontsize=6, loc="best")
    fig.suptitle("end-effector paths from one evaluation start, x-z projection (o: start)", fontsize=10)
    save(fig, folder, "paths.png", 100)


def curves_figure(folder):
    """Success and mean episode length against environment steps, one pair of panels per task
    (at most 8 tasks to a row): learning units as mean over seeds with a min-max band; units
    without a learner (the planner, lwm) as a dashed line at their mean over seeds, for
    comparison (the paper's Fig. 6b)."""
    curves = defaultdict(list)  # (task, pipeline) -> [[(steps, success, length)]]
    flat = defaultdict(list)  # (task, pipeline) -> [(success, length)]
    for r in results(folder):
        key = (r["unit"]["task"], r["unit"]["pipeline"])
        learning = r.get("learning")
        if learning and learning.get("curve"):
            curves[key].append([(c["env_steps"], c["success_rate"], c["mean_length"]) for c in learning["curve"]])
        else:
            flat[key].append((r["summary"]["success_rate"], r["summary"]["mean_length"]))
    if not curves:
        return
    tasks = sorted({t for t, _ in curves})
    blocks, ncols = grid(len(tasks), 8)
    fig, axes = plt.subplots(2 * blocks, ncols, figsize=(4.5 * ncols, 7.2 * blocks), squeeze=False)
    pipelines = sorted({p for _, p in curves} | {p for _, p in flat})
    colors = {p: f"C{i}" for i, p in enumerate(pipelines)}  # one colour per pipeline in every panel
    def panels(slot):  # the success and length axes of the slot-th task
        return axes[2 * (slot // ncols)][slot % ncols], axes[2 * (slot // ncols) + 1][slot % ncols]

    for slot in range(len(tasks), blocks * ncols):
        for ax in panels(slot):
            ax.axis("off")
    for slot, task in enumerate(tasks):
        top, bottom = panels(slot)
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
    save(fig, folder, "curves.png", 100)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_report.py BATCH_FOLDER")
    folder = sys.argv[1]
    with open(os.path.join(folder, "report.csv")) as f:
        rows = list(csv.DictReader(f))
    if rows:
        success_figure(folder, rows)
        reward_length_figure(folder, rows)
    curves_figure(folder)
    paths_figure(folder)


if __name__ == "__main__":
    main()
