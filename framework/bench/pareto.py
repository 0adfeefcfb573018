"""The Pareto front of (time, error) points, and the chart of error against time with the front marked."""

from __future__ import annotations

from pathlib import Path


def front(points: list[tuple[float, float]]) -> list[bool]:
    """For each (time, error): True when no other point is at least as fast and as accurate and better in one."""
    return [not any(t2 <= t and e2 <= e and (t2 < t or e2 < e) for t2, e2 in points) for t, e in points]


def chart(result: dict, path: Path) -> None:
    """One panel per scene: RMS error against ms per frame, log-log, the front joined and its methods named.
    matplotlib is the optional extra `chart`; the caller says what to install when it is missing."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cases = result["cases"]
    fig, axes = plt.subplots(1, len(cases), figsize=(5 * len(cases), 4.2), squeeze=False)
    for ax, case in zip(axes[0], cases):
        rows = case["methods"]
        for r in rows:
            ax.scatter(r["ms"], r["rms"], s=36 if r["pareto"] else 18, c="C3" if r["pareto"] else "C0",
                       marker="o" if r["owner"] == "GL" else "s", zorder=3)
            ax.annotate(r["label"], (r["ms"], r["rms"]), fontsize=7, xytext=(4, 3), textcoords="offset points")
        best = sorted((r["ms"], r["rms"]) for r in rows if r["pareto"])
        ax.plot([p[0] for p in best], [p[1] for p in best], "C3--", lw=1, zorder=2, label="Pareto front")
        ax.axhline(case["truth_self_rms"], color="0.6", lw=0.8, ls=":", label="ground truth's own RMS")
        ax.set(xscale="log", yscale="log", xlabel="ms per frame (median)", ylabel="RMS error (linear RGB)",
               title=case["name"])
        ax.grid(True, which="both", lw=0.3)
        ax.legend(fontsize=7, loc="upper right")
    fig.suptitle(f"{result['device']}, {result['size'][0]}×{result['size'][1]}: circles GL, squares solution hooks",
                 fontsize=9)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
