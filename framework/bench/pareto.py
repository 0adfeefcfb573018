"""The Pareto front of (time, error) points, and the chart of error against time with the front marked."""

from __future__ import annotations

from pathlib import Path


def front(points: list[tuple[float, float]]) -> list[bool]:
    """For each (time, error): True when no other point is at least as fast and as accurate and better in one."""
    return [not any(t2 <= t and e2 <= e and (t2 < t or e2 < e) for t2, e2 in points) for t, e in points]


def chart(result: dict, path: Path) -> None:
    """One panel per scene: RMS error against ms per frame, log-log, one colour per method, the front joined.
    matplotlib is the optional extra `chart`; the caller says what to install when it is missing."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cases = result["cases"]
    names = [r["label"] for r in cases[0]["methods"]]
    colour = {name: plt.get_cmap("tab20")(i % 20) for i, name in enumerate(names)}  # one per method, every panel
    fig, axes = plt.subplots(1, len(cases), figsize=(5 * len(cases), 4.6), squeeze=False)
    for ax, case in zip(axes[0], cases):
        rows = case["methods"]
        best = sorted((r["ms"], r["rms"]) for r in rows if r["pareto"])
        ax.plot([p[0] for p in best], [p[1] for p in best], "k--", lw=0.8, zorder=2)
        for r in rows:
            ax.scatter(r["ms"], r["rms"], s=70 if r["pareto"] else 30, color=colour[r["label"]],
                       marker="o" if r["owner"] == "GL" else "s", edgecolors="k" if r["pareto"] else "none",
                       linewidths=1.2, zorder=3)
        ax.axhline(case["truth_self_rms"], color="0.6", lw=0.8, ls=":")
        ax.set(xscale="log", yscale="log", xlabel="ms per frame (median)", ylabel="RMS error (linear RGB)",
               title=case["name"])
        ax.grid(True, which="both", lw=0.3)
        ax.tick_params(which="minor", labelsize=6)
    owner = {r["label"]: r["owner"] for r in cases[0]["methods"]}
    handles = [plt.Line2D([], [], ls="", marker="o" if owner[n] == "GL" else "s", color=colour[n]) for n in names]
    fig.legend(handles, names, loc="lower center", ncol=min(len(names), 6), fontsize=8, frameon=False)
    fig.suptitle(f"{result['device']}, {result['size'][0]}×{result['size'][1]}: circles GL, squares the solutions' "
                 "hooks; ringed and joined: the Pareto front; dotted: the ground truth's own RMS", fontsize=9)
    fig.tight_layout(rect=(0, 0.12, 1, 1))
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
