#!/usr/bin/env python3
"""Pictures of a match report (the JSON of parallax_match_report):
  heat_*.png   the ball's heat map over the pitch in play-on, overall and while each team had it;
  shots_*.png  for each team, every shot's origin (coloured by outcome) and every goal's touch
               chain (numbered in order, the scorer's touch last).
One pair per match, and with --team NAME one pair over all matches, each turned so that NAME
attacks to the right. Usage: match_plots.py REPORT.json OUT_DIR [--team NAME]
"""
import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

L, W = 52.5, 34.0
RESULT_COLOURS = {"goal": "#d62728", "saved": "#1f77b4", "blocked": "#ff7f0e", "missed": "#7f7f7f",
                  "other": "#9467bd"}


def pitch(ax):
    ax.set_facecolor("#3a7d3a")
    kw = dict(color="white", lw=1)
    ax.plot([-L, L, L, -L, -L], [-W, -W, W, W, -W], **kw)
    ax.plot([0, 0], [-W, W], **kw)
    ax.add_patch(plt.Circle((0, 0), 9.15, fill=False, **kw))
    for s in (-1, 1):
        ax.plot([s * L, s * 36, s * 36, s * L], [-20.16, -20.16, 20.16, 20.16], **kw)
        ax.plot([s * L, s * 47, s * 47, s * L], [-9.16, -9.16, 9.16, 9.16], **kw)
        ax.plot([s * L, s * (L + 1.5), s * (L + 1.5), s * L], [-7.01, -7.01, 7.01, 7.01], **kw)
    ax.set_xlim(-L - 3, L + 3)
    ax.set_ylim(W + 3, -W - 3)  # the server's y points down the screen
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])


def turned(p, flip):
    return (-p[0], -p[1]) if flip else (p[0], p[1])


def heat_array(h, key, flip):
    a = np.array(h[key], dtype=float).reshape(h["bins_y"], h["bins_x"])
    return a[::-1, ::-1] if flip else a


def plot_heat(panels, title, path):
    fig, axes = plt.subplots(1, len(panels), figsize=(6 * len(panels), 4.4))
    axes = np.atleast_1d(axes)
    for ax, (label, arr) in zip(axes, panels):
        pitch(ax)
        total = arr.sum()
        share = arr / total * 100 if total > 0 else arr
        im = ax.imshow(share, extent=(-L, L, W, -W), cmap="magma", alpha=0.85, interpolation="bilinear")
        ax.set_title(label, fontsize=10)
        fig.colorbar(im, ax=ax, fraction=0.03, label="% of cycles")
    fig.suptitle(title, fontsize=11)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def plot_shots(teams, title, path):
    """teams: list of (label, shots, goals) with positions already turned."""
    fig, axes = plt.subplots(1, len(teams), figsize=(6.5 * len(teams), 4.6))
    axes = np.atleast_1d(axes)
    for ax, (label, shots, goals) in zip(axes, teams):
        pitch(ax)
        for res, colour in RESULT_COLOURS.items():
            pts = [s["pos"] for s in shots if s["result"] == res]
            if pts:
                xs, ys = zip(*pts)
                ax.scatter(xs, ys, s=28, c=colour, edgecolors="black", linewidths=0.4, zorder=3,
                           label=f"{res} ({len(pts)})")
        for g in goals:
            chain = g["chain"]
            if not chain:
                continue
            xs = [c["pos"][0] for c in chain]
            ys = [c["pos"][1] for c in chain]
            ax.plot(xs, ys, color="yellow", lw=1, alpha=0.8, zorder=2)
            for k, c in enumerate(chain):
                colour = "yellow" if c["same_side"] else "cyan"
                ax.annotate(str(k + 1), (c["pos"][0], c["pos"][1]), fontsize=6, color=colour, zorder=4)
        ax.set_title(f"{label}: {len(shots)} shots, {len(goals)} goals (yellow: goal chains, "
                     f"cyan: opponents' touches)", fontsize=8)
        if shots:
            ax.legend(loc="lower left", fontsize=6, framealpha=0.6)
    fig.suptitle(title, fontsize=11)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def team_items(match, side, flip):
    shots = [dict(s, pos=turned(s["pos"], flip)) for s in match["shots"] if s["side"] == side]
    goals = []
    for g in match["teams"][side]["goals_detail"]:
        chain = [dict(c, pos=turned(c["pos"], flip), same_side=c["side"] == side) for c in g["chain"]]
        goals.append(dict(g, chain=chain))
    return shots, goals


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("report")
    ap.add_argument("out_dir")
    ap.add_argument("--team", default="")
    a = ap.parse_args()
    try:
        rep = json.load(open(a.report))
    except (OSError, ValueError) as e:
        print(f"match_plots: cannot read {a.report}: {e}", file=sys.stderr)
        return 1
    os.makedirs(a.out_dir, exist_ok=True)
    written = []
    agg_heat = None
    agg = {"us": ([], []), "them": ([], [])}
    for i, m in enumerate(rep["matches"]):
        stem = os.path.splitext(os.path.basename(m["file"]))[0].replace(".rcg", "")
        stem = f"{i + 1:03d}-{os.path.basename(os.path.dirname(m['file'])) or stem}"
        names = {s: m["teams"][s]["name"] for s in ("l", "r")}
        score = f"{names['l']} {m['teams']['l']['goals']}:{m['teams']['r']['goals']} {names['r']}"
        h = m["heat"]
        plot_heat([("ball, all play-on", heat_array(h, "all", False)),
                   (f"ball while {names['l']} had it", heat_array(h, "l", False)),
                   (f"ball while {names['r']} had it", heat_array(h, "r", False))],
                  f"{score} ({names['l']} attacks right)", os.path.join(a.out_dir, f"heat_{stem}.png"))
        plot_shots([(names[s], *team_items(m, s, False)) for s in ("l", "r")], score,
                   os.path.join(a.out_dir, f"shots_{stem}.png"))
        written += [f"heat_{stem}.png", f"shots_{stem}.png"]
        if a.team and a.team in names.values():
            ours = "l" if names["l"] == a.team else "r"
            theirs = "r" if ours == "l" else "l"
            flip = ours == "r"
            arrs = [heat_array(h, k, flip) for k in ("all", ours, theirs)]
            agg_heat = arrs if agg_heat is None else [x + y for x, y in zip(agg_heat, arrs)]
            for key, side in (("us", ours), ("them", theirs)):
                s, g = team_items(m, side, flip)
                agg[key][0].extend(s)
                agg[key][1].extend(g)
    if agg_heat is not None:
        n = len(rep["matches"])
        plot_heat([("ball, all play-on", agg_heat[0]), (f"ball while {a.team} had it", agg_heat[1]),
                   ("ball while the opponents had it", agg_heat[2])],
                  f"{n} matches, {a.team} attacks right", os.path.join(a.out_dir, "heat_all.png"))
        plot_shots([(a.team, *agg["us"]), ("opponents", *agg["them"])],
                   f"{n} matches, {a.team} attacks right", os.path.join(a.out_dir, "shots_all.png"))
        written += ["heat_all.png", "shots_all.png"]
    print(f"match_plots: {len(written)} pictures in {a.out_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
