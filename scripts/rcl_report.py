#!/usr/bin/env python3
"""Per-player command discipline from an rcssserver text log (.rcl or .rcl.gz).

For every player of the named teams (default: all): play-on cycles, cycles with exactly one body
command (dash, turn, kick, tackle, catch, move), with none, and with more than one. Exits non-zero
when a player of the checked teams issues exactly one body command in less than --min-share of
its play-on cycles.

usage: rcl_report.py MATCH.rcl[.gz] [--team NAME ...] [--min-share 0.99]
"""
import argparse
import collections
import gzip
import re
import sys

BODY = re.compile(r"\((dash|turn|kick|tackle|catch|move)\b")
RECV = re.compile(r"^(\d+),(\d+)\tRecv (.+)_(\d+): (.*)$")
REFEREE = re.compile(r"^(\d+),(\d+)\t\(referee (\S+)\)")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("rcl")
    ap.add_argument("--team", action="append", default=[])
    ap.add_argument("--min-share", type=float, default=0.99)
    args = ap.parse_args()
    opener = gzip.open if args.rcl.endswith(".gz") else open
    mode = "before_kick_off"
    play_on_cycles = set()
    body = collections.defaultdict(lambda: collections.Counter())  # player -> cycle -> n
    players = set()
    cycle_mode = {}  # the mode when the cycle's first command arrived: what players decided under
    with opener(args.rcl, "rt", errors="replace") as f:
        for line in f:
            m = REFEREE.match(line)
            if m:
                # The referee line is logged when the mode changes, after the commands players
                # sent for that cycle under the old mode: it governs the lines that follow.
                mode = m.group(3)
                continue
            m = RECV.match(line)
            if not m:
                continue
            t, stop, team, unum, text = int(m.group(1)), int(m.group(2)), m.group(3), m.group(4), m.group(5)
            if team.endswith("_Coach") or (args.team and team not in args.team):
                continue
            who = f"{team}_{unum}"
            players.add(who)
            if stop != 0:
                continue
            cycle_mode.setdefault(t, mode)
            if cycle_mode[t] == "play_on":
                play_on_cycles.add(t)
                body[who][t] += len(BODY.findall(text))
    failed = False
    print(f"{'player':<16} {'play_on':>7} {'one':>7} {'none':>6} {'many':>5} {'share':>7}")
    for who in sorted(players, key=lambda w: (w.rsplit('_', 1)[0], int(w.rsplit('_', 1)[1]))):
        counts = body[who]
        n = len(play_on_cycles)
        one = sum(1 for t in play_on_cycles if counts.get(t, 0) == 1)
        many = sum(1 for t in play_on_cycles if counts.get(t, 0) > 1)
        none = n - one - many
        share = one / n if n else 0.0
        if share < args.min_share:
            failed = True
        print(f"{who:<16} {n:>7} {one:>7} {none:>6} {many:>5} {share:>7.4f}")
    sys.exit(1 if failed or not players else 0)


if __name__ == "__main__":
    main()
