#!/usr/bin/env python3
"""Seed corpus for the message-parser fuzzer from the recorded matches (../shared/data).

Every .ocl(.gz) there holds the messages one player or coach received, one per line. Each distinct
message kind (init, server_param, player_type, sense_body, see, hear, ...) is kept a few times,
plus every STRIDE-th line, one file per message, named by its hash. Without the data, a handful of
built-in messages are written so that the fuzzer still starts from the protocol's shape.

usage: build_corpus.py DATA_DIR OUT_DIR [--per-kind N] [--stride S]
"""
import argparse
import gzip
import hashlib
import os
import re
import sys

BUILTIN = [
    "(init l 1 before_kick_off)",
    "(init r ok)",
    "(reconnect l play_on)",
    "(error no_more_team_or_player_or_goalie)",
    "(server_param (synch_mode 1) (goal_width 14.02))",
    "(player_type (id 0) (player_speed_max 1.05) (stamina_inc_max 45))",
    "(sense_body 0 (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0))",
    "(see 12 ((f c) 10.5 -3 0 0) ((b) 5 0 -0.1 0.2) ((p \"T\" 2) 7.4 12 0 0 90 0) ((l b) 30 -80))",
    "(hear 5 referee kick_off_l)",
    "(hear 7 -30 our 3 \"abc\")",
    "(see_global 0 ((g l) -52.5 0) ((b) 0 0 0 0) ((p \"T\" 1 goalie) -50 0 0 0 0 0))",
    "(change_player_type 3 4)",
    "(ok synch_see)",
    "(think)",
]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("data")
    ap.add_argument("out")
    ap.add_argument("--per-kind", type=int, default=8)
    ap.add_argument("--stride", type=int, default=2000)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    seen = set()

    def write(msg):
        data = msg.encode("utf-8", "surrogateescape")
        h = hashlib.sha1(data).hexdigest()
        if h in seen:
            return
        seen.add(h)
        with open(os.path.join(args.out, h), "wb") as f:
            f.write(data)

    for m in BUILTIN:
        write(m)
    kinds = {}
    files = []
    if os.path.isdir(args.data):
        for d, _, names in os.walk(args.data):
            files += [os.path.join(d, n) for n in names if n.endswith((".ocl", ".ocl.gz"))]
    for path in sorted(files):
        opener = gzip.open if path.endswith(".gz") else open
        with opener(path, "rt", errors="surrogateescape") as f:
            for i, line in enumerate(f):
                line = line.rstrip("\n")
                if not line:
                    continue
                m = re.match(r"\((\w+)", line)
                kind = m.group(1) if m else "?"
                if kind == "hear":  # referee, self, coach and teammates differ a lot
                    parts = line.split(" ", 3)
                    kind += ":" + (parts[2] if len(parts) > 2 and not parts[2].lstrip("-").isdigit() else "player")
                if kinds.get(kind, 0) < args.per_kind or i % args.stride == 0:
                    kinds[kind] = kinds.get(kind, 0) + 1
                    write(line)
    print(f"build_corpus: {len(seen)} seeds from {len(files)} recordings in {args.out}"
          + ("" if files else f" (no recordings under {args.data}: built-in seeds only)"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
