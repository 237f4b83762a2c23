#!/usr/bin/python3
"""Draws one unit's result file: x-z projections of planned vs executed end-effector paths
(the paper's Fig. 4/5 view), per-episode lengths coloured by outcome and, for a unit with a
learner, its learning curve (success and mean episode length of the learned policy against
environment steps, the planner's own rates as dotted lines: the paper's Fig. 6)."""
import argparse
import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("result", help="result.json written by `lwm run`")
    ap.add_argument("--out", default=None, help="PNG file (default: beside the result)")
    ap.add_argument("--episodes", type=int, default=6, help="episodes drawn in the path panel")
    args = ap.parse_args()
    with open(args.result) as f:
        r = json.load(f)
    out = args.out or args.result.rsplit("/", 1)[0] + "/figure.png"
    eps = r["episodes"]
    s = r["summary"]
    title = "%s - %s (seed %s): %.0f%% success, mean length %.1f" % (
        r["unit"]["task"], r["unit"]["pipeline"], r["unit"]["seed"],
        100 * s["success_rate"], s["mean_length"])

    curve = (r.get("learning") or {}).get("curve") or []
    if curve:
        fig, (ax_path, ax_len, ax_learn) = plt.subplots(1, 3, figsize=(17, 4.8))
    else:
        fig, (ax_path, ax_len) = plt.subplots(1, 2, figsize=(12, 4.8))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for k, e in enumerate(eps[: args.episodes]):
        c = colors[k % len(colors)]
        if e["planned"]:
            ax_path.plot([p[0] for p in e["planned"]], [p[2] for p in e["planned"]], "--", color=c, lw=1,
                         label="planned" if k == 0 else None)
        ax_path.plot([p[0] for p in e["executed"]], [p[2] for p in e["executed"]], "-", color=c, lw=1.5,
                     label="executed" if k == 0 else None)
        ax_path.plot(e["goal"][0], e["goal"][2], "*", color=c, ms=12)
    ax_path.set_xlabel("x (m)")
    ax_path.set_ylabel("z (m)")
    ax_path.set_title("end-effector paths, x-z projection (* goal)")
    ax_path.legend(loc="best")
    ax_path.set_aspect("equal", adjustable="datalim")

    outcome_color = {"success": "tab:green", "failure": "tab:red"}
    ax_len.bar([e["index"] for e in eps], [e["length"] for e in eps],
               color=[outcome_color.get(e["status"], "tab:gray") for e in eps])
    ax_len.axhline(r["task"]["horizon"], color="k", lw=0.8, ls=":")
    ax_len.set_xlabel("episode")
    ax_len.set_ylabel("steps (green: success, red: failure, grey: error)")
    ax_len.set_title("episode length (dotted: horizon)")
    if curve:
        steps = [c["env_steps"] for c in curve]
        ax_learn.plot(steps, [100 * c["success_rate"] for c in curve], "o-", color="tab:green",
                      label="learned policy: success %")
        ax_learn.axhline(100 * s["success_rate"], color="tab:green", ls=":", lw=1, label="planner: success %")
        ax_learn.set_ylim(-5, 105)
        ax_learn.set_xlabel("environment steps (planner demonstrations included)")
        ax_learn.set_ylabel("success (%)")
        ax_steps = ax_learn.twinx()
        ax_steps.plot(steps, [c["mean_length"] for c in curve], "s-", color="tab:blue",
                      label="learned policy: mean length")
        ax_steps.axhline(s["mean_length"], color="tab:blue", ls=":", lw=1, label="planner: mean length")
        ax_steps.set_ylim(0, 1.15 * max([c["mean_length"] for c in curve] + [s["mean_length"]]))
        ax_steps.set_ylabel("mean episode length (steps)")
        lines = ax_learn.get_legend_handles_labels()
        more = ax_steps.get_legend_handles_labels()
        ax_learn.legend(lines[0] + more[0], lines[1] + more[1], loc="center right", fontsize=8)
        last = curve[-1]
        ax_learn.set_title("learning curve: %.0f%% success, length %.1f at %d steps" % (
            100 * last["success_rate"], last["mean_length"], last["env_steps"]))
    fig.suptitle(title + "\nworld model: " + r["program"]["world_model"], fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print("figure:", out)


if __name__ == "__main__":
    main()
