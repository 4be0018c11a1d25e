"""hibre plot LOG: the paper's figures from a run's log, as PNG and SVG.

path     the robot's path with the obstacles, the target and the start (Figs. 2, 12-14 left);
         where AVOID drove with the task and where each servo task began
image    the feature trajectories in the image plane, its border, the desired points (Figs. 1, 2, 4, 5 right)
gains    each lambda_i, and mu once the servo blends, over time (Fig. 3 right)
speeds   linear and angular speeds, and the wheel speeds against their limit (Fig. 15B)
wall     the line tasks (follow-wall, turn-corner; Fig. 14): the wall's distance (against
         each follow-wall's d*) and the base's angle to it as the servo sees them, the line's
         error, where AVOID blended in
         (only for runs that have them)

Marks show where features were lost (and where avoid was active). figures.json
holds the plotted series. `--compare LOG LOG...` overlays several runs."""
import argparse
import bisect
import json
import os
import sys

from . import draw, logio, rundata

FIGURES = ("path", "image", "gains", "speeds", "wall")


def _legend(ax):
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7, loc="best")


def _save(fig, out, name, written):
    for ext in ("png", "svg"):
        path = os.path.join(out, f"{name}.{ext}")
        fig.savefig(path, dpi=110, bbox_inches="tight")
        written.append(path)


def _at(ts, t):
    """Index of the first sample at or after t (the last if none)."""
    return min(bisect.bisect_left(ts, t), len(ts) - 1)


def _path(ax, d, color, label, several):
    xs, ys = d.truth.column("x"), d.truth.column("y")
    ax.plot(xs, ys, color=color, lw=1.5, label=label)
    if xs and not several:
        # Where AVOID drove with the task (Figs. 12-14: the robot goes round the obstacles there).
        near = set(_at(d.truth.t, t) for t in rundata.avoid_times(d))
        spans = _spans(d.truth.t, [i in near or (i + 1) in near for i in range(len(xs))])
        for k, (a, b) in enumerate(spans):
            i, j = _at(d.truth.t, a), _at(d.truth.t, b) + 1
            ax.plot(xs[i:j], ys[i:j], color="tab:orange", lw=3.5, alpha=0.6, solid_capstyle="round",
                    label="AVOID blended in" if k == 0 else None)
        # Where each task began (Fig. 14: follow a wall, turn the corner, follow a wall, go to the target).
        for k, (t, name) in enumerate(rundata.task_starts(d)):
            i = _at(d.truth.t, t)
            ax.plot(xs[i], ys[i], "|", color="k", ms=12, mew=1.5, label="a task begins" if k == 0 else None)
            ax.annotate(f"{k + 1}: {name}", (xs[i], ys[i]), textcoords="offset points", xytext=(4, -10),
                        fontsize=7)
    lost = set(rundata.lost_times(d))
    marks = [(x, y) for t, x, y in zip(d.truth.t, xs, ys) if t in lost]
    if marks:
        ax.plot(*zip(*marks), "x", color="tab:red", ms=7, label=f"{label}: features lost")
    hits = [(x, y) for r, x, y in zip(d.truth.rows, xs, ys) if r["collision"]]
    if hits:
        ax.plot(*zip(*hits), ".", color="k", ms=3, label=f"{label}: collision")


def _image(ax, d, color, label, several):
    tracks = rundata.feature_tracks(d)
    for i, pts in sorted(tracks.items()):
        us, vs = zip(*pts)
        ax.plot(us, vs, color=color if several else f"C{i}", lw=1,
                label=(label if i == 0 else None) if several else f"point {i}")
        ax.plot(us[0], vs[0], "o", color=color if several else f"C{i}", ms=4)
    lost = [(u, v) for r in d.features.rows if r["lost"] for u, v, _ in r["points"]]
    if lost:  # where the tracker last estimated the points when it lost them
        ax.plot(*zip(*lost), "x", color="tab:red", ms=8, ls="", label=f"{label + ': ' if several else ''}lost")
    star = rundata.desired_points(d)
    if star:
        ax.plot([p[0] for p in star], [p[1] for p in star], "s", mfc="none", mec="k", ms=9,
                ls="", label="desired" if not several or label else None)


def _gains(ax, d, color, label, several):
    rows = d.servo.rows
    if not rows:
        return
    n = max(len(r["lambdas"]) for r in rows)
    for i in range(n):
        ts = [t for t, r in zip(d.servo.t, rows) if len(r["lambdas"]) > i]
        ls = [r["lambdas"][i] for r in rows if len(r["lambdas"]) > i]
        comp = f"lambda_{i} ({'u' if i % 2 == 0 else 'v'})"
        ax.plot(ts, ls, color=color if several else f"C{i}", lw=1,
                ls="-" if i % 2 == 0 else "--", label=(label if i == 0 else None) if several else comp)
    mus = [(t, r["mu"]) for t, r in zip(d.servo.t, rows) if r["mu"] is not None]
    if mus:
        ax2 = ax.twinx()
        ax2.plot(*zip(*mus), color="k", lw=1.5, label="mu")
        ax2.set_ylabel("mu")
        # Each stretch where mu > 0 (avoid's command in the blend) is shaded.
        spans, start = [], None
        for t, mu in mus:
            if mu > 0 and start is None:
                start = t
            elif mu <= 0 and start is not None:
                spans.append((start, t))
                start = None
        if start is not None:
            spans.append((start, mus[-1][0]))
        for k, (a, b) in enumerate(spans):
            ax.axvspan(a, b, color="tab:orange", alpha=0.15, label="avoid active" if k == 0 else None)


def _speeds(axes, d, color, label, limit, several):
    ax_v, ax_w, ax_q = axes
    ax_v.plot(d.truth.t, d.truth.column("v"), color=color, lw=1, label=label)
    ax_w.plot(d.truth.t, d.truth.column("w"), color=color, lw=1, label=label)
    ax_q.plot(d.motors.t, d.motors.column("q_ri"), color=color if several else "C0", lw=1,
              label=f"{label}: right" if several else "right wheel")
    ax_q.plot(d.motors.t, d.motors.column("q_le"), color=color if several else "C1", lw=1, ls="--",
              label=f"{label}: left" if several else "left wheel")
    for s in (limit, -limit):
        ax_q.axhline(s, color="tab:red", lw=1, ls=":")
    for t in rundata.lost_times(d):
        ax_v.axvline(t, color="tab:red", lw=0.5, alpha=0.5)


def _spans(ts, flags):
    """(start, end) of each stretch where flags holds."""
    spans, start = [], None
    for t, f in zip(ts, flags):
        if f and start is None:
            start = t
        elif not f and start is not None:
            spans.append((start, t))
            start = None
    if start is not None:
        spans.append((start, ts[-1]))
    return spans


def _wall(axes, d, color, label, several, d_stars):
    ax_d, ax_a, ax_e = axes
    ts, rows = d.wall.t, d.wall.rows
    # The wall's distance, angle and the line's error are FollowWall's
    # (TurnCorner steers on a path round the corner, on no line error): gaps
    # elsewhere.
    nan = float("nan")
    follow = [r["task"] == "FollowWall" and r["state"] == "following" for r in rows]
    ax_d.plot(ts, [r["wall_distance_m"] if f else nan for r, f in zip(rows, follow)], color=color, lw=1,
              label=label)
    ax_a.plot(ts, [r["wall_angle"] if f else nan for r, f in zip(rows, follow)], color=color, lw=1, label=label)
    ax_e.plot(ts, [r["e"][0] if f else nan for r, f in zip(rows, follow)], color=color if several else "C0", lw=1,
              label=f"{label}: rho" if several else "e_rho")
    ax_e.plot(ts, [r["e"][1] if f else nan for r, f in zip(rows, follow)], color=color if several else "C1", lw=1,
              ls="--", label=f"{label}: theta" if several else "e_theta (rad)")
    if several:
        return
    # Each FollowWall's d* (the mission's wall_distance_m) and the issue's +-0.10 m about it.
    for k, ((a, b), d_star) in enumerate(zip(_spans(ts, follow), d_stars)):
        if isinstance(d_star, (int, float)):
            ax_d.hlines(d_star, a, b, color="k", lw=1, ls="--", label="d*" if k == 0 else None)
            ax_d.fill_between([a, b], d_star - 0.10, d_star + 0.10, color="0.5", alpha=0.12, lw=0,
                              label="d* +- 0.10 m" if k == 0 else None)
    for k, (a, b) in enumerate(_spans(ts, [r["blending"] for r in rows])):
        for ax in axes:
            ax.axvspan(a, b, color="tab:orange", alpha=0.15, label="AVOID blended in" if k == 0 and ax is ax_d else None)
    # Where each task (and TurnCorner's phase) begins; a task's end is the next one's start.
    last = None
    for t, r in zip(ts, rows):
        if r["state"] in ("done", "failed", "stopped"):
            continue
        name = r["task"] if r["task"] != "TurnCorner" else f"TurnCorner: {r['state']}"
        if name != last:
            ax_d.axvline(t, color="0.5", lw=0.7, ls=":")
            ax_d.annotate(name, (t, 1.0), xycoords=("data", "axes fraction"), fontsize=6, rotation=90,
                          va="top", ha="right")
            last = name


def draw_all(runs, contexts, out):
    import matplotlib.pyplot as plt
    several = len(runs) > 1
    colors = [f"C{i}" for i in range(len(runs))]
    written = []
    fig, ax = plt.subplots(figsize=(7, 5.5))
    draw.world_top_view(ax, contexts[0]["world"])
    for d, c in zip(runs, colors):
        _path(ax, d, c, d.name, several)
    ax.set_title("path (ground truth)")
    _legend(ax)
    _save(fig, out, "path", written)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 5.5))
    draw.image_plane(ax, runs[0].image_size)
    for d, c in zip(runs, colors):
        _image(ax, d, c, d.name, several)
    ax.set_title("features in the image plane")
    _legend(ax)
    _save(fig, out, "image", written)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 4.5))
    for d, c in zip(runs, colors):
        _gains(ax, d, c, d.name, several)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("lambda_i")
    ax.set_title("gains" if any(d.servo.rows for d in runs) else "gains (no servo in this run)")
    _legend(ax)
    _save(fig, out, "gains", written)
    plt.close(fig)

    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    for d, c, ctx in zip(runs, colors, contexts):
        _speeds(axes, d, c, d.name, ctx["wheel_speed_max"], several)
    axes[0].set_ylabel("v (m/s)")
    axes[1].set_ylabel("w (rad/s)")
    axes[2].set_ylabel("wheel speed (rad/s)")
    axes[2].set_xlabel("t (s)")
    _legend(axes[2])
    axes[0].set_title("speeds (limits dotted)")
    _save(fig, out, "speeds", written)
    plt.close(fig)

    if any(d.wall.rows for d in runs):
        fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
        for d, c, ctx in zip(runs, colors, contexts):
            if d.wall.rows:
                _wall(axes, d, c, d.name, several, ctx.get("wall_distances", []))
        axes[0].set_ylabel("wall distance (m)")
        axes[1].set_ylabel("angle to the wall (rad)")
        axes[2].set_ylabel("line error")
        axes[2].set_xlabel("t (s)")
        axes[0].set_title("the line tasks: the wall as the servo sees it")
        _legend(axes[0])
        _legend(axes[2])
        _save(fig, out, "wall", written)
        plt.close(fig)
    return written


def figures_json(runs, out):
    """The plotted series, so that a user (or a test) can check them against the log."""
    doc = {"runs": [{"name": d.name, "damaged": d.damaged,
                     "path": {"t": d.truth.t, "x": d.truth.column("x"), "y": d.truth.column("y")},
                     "feature_tracks": {str(i): pts for i, pts in rundata.feature_tracks(d).items()},
                     "features_lost_t": rundata.lost_times(d),
                     "desired_px": rundata.desired_points(d),
                     "wall": {"t": d.wall.t, "distance_m": d.wall.column("wall_distance_m"),
                              "task": d.wall.column("task"), "blending": d.wall.column("blending")},
                     "task_starts": [{"t": t, "task": name} for t, name in rundata.task_starts(d)]}
                    for d in runs]}
    path = os.path.join(out, "figures.json")
    with open(path, "w") as f:
        json.dump(doc, f)
    return path


def main(argv=None):
    p = argparse.ArgumentParser(prog="hibre plot", description=__doc__.split("\n\n")[0],
                                epilog="\n\n".join(__doc__.split("\n\n")[1:]),
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("logs", nargs="+", metavar="LOG", help="a run's run.lcmlog")
    p.add_argument("--compare", action="store_true", help="overlay several runs in each figure")
    p.add_argument("--out", help="folder of the figures (default: plots/ beside the (first) log)")
    p.add_argument("-q", "--quiet", action="store_true", help="do not list the files written")
    args = p.parse_args(sys.argv[1:] if argv is None else argv)
    if len(args.logs) > 1 and not args.compare:
        p.error("several logs: add --compare to overlay them")
    for log in args.logs:
        if not os.path.isfile(log):
            p.error(f"{log}: no such file")
    out = args.out or os.path.join(os.path.dirname(os.path.abspath(args.logs[0])),
                                   "plots-compare" if args.compare else "plots")
    os.makedirs(out, exist_ok=True)
    import matplotlib
    matplotlib.use("Agg")
    types = logio.Types()
    runs = [rundata.load(log, types) for log in args.logs]
    names = [d.name for d in runs]
    if len(set(names)) < len(names):  # same folder names: tell them apart by position
        for i, d in enumerate(runs):
            d.name = f"{i + 1}: {d.name}"
    for log, d in zip(args.logs, runs):
        if not (d.truth.rows or d.features.rows or d.servo.rows or d.motors.rows or d.wall.rows):
            print(f"hibre plot: {log}: nothing to plot (no ground truth, features, servo state "
                  "or motor commands in it)", file=sys.stderr)
            return 1
    contexts = [rundata.run_context(log) for log in args.logs]
    written = draw_all(runs, contexts, out) + [figures_json(runs, out)]
    if not args.quiet:
        for w in written:
            print(w)
    return 0


if __name__ == "__main__":
    sys.exit(main())
