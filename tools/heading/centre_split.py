#!/usr/bin/env python3
"""Where a circle-decided walk's calibration goes wrong: the calibration circle's compass.json (operator
procedure) against the reference (a clean stadium lap of the same NavMote), per walk and seed.

dX / dY: the operator's centre less the reference's, uT along the sensor's X (forward: the circle's pitch) and
Y (sideways: a one-way circle's centripetal residue and lean); ratio: Ysf / Xsf of both; pitch: what
CircleRefit.pitch levelled (independent captures only: our accuracy command's compass.json carries no note).
At Bh ~ 22 uT, 0.2 uT off-centre is about 0.5 deg of heading, one cycle per turn.

  java -jar netconsole/target/netconsole.jar accuracy --seeds 8 --no-tracks --lowerback-trials 0 \
      --walks letter-n,letter-d,building,circle [--both-ways] --work DIR
  python3 tools/heading/centre_split.py ours DIR
  mvn -B -q -pl e2e -am test -DskipTests -Dmeasure=IndependentMeasure -Dmeasure.args=walks -Dmeasure.keep=true
  python3 tools/heading/centre_split.py independent /tmp/IndependentMeasureNNN [-2w]   # -2w: walksBothWays
"""
import json
import os
import re
import statistics
import sys


def load(p):
    return json.load(open(p)) if os.path.exists(p) else None


def main(mode, d, suffix=""):
    ours = mode == "ours"
    walks = ["letter-n", "letter-d", "building", "circle"] if ours else ["letter_n", "letter_d", "corridors", "circle"]
    for w in walks:
        rows = []
        for s in range(1, 21):
            if ours:
                a, b = load(f"{d}/{w}-{s}-compass.json"), load(f"{d}/{w}-ref-{s}-compass.json")
            else:
                a, b = load(f"{d}/{w}{s}{suffix}/compass.json"), load(f"{d}/{w}{s}-ref{suffix}/compass.json")
            if not a or not b:
                continue
            note = a.get("refinement", "")
            m = re.search(r"pitched ([+-][\d.]+) deg .*?(\d+) heading sectors\): centre ([+-][\d.]+) uT", note)
            pitch = f"pitch {m.group(1)} deg from {m.group(2)} sectors" if m else ("no pitch" if note else "")
            dx, dy = a["xoff"] - b["xoff"], a["yoff"] - b["yoff"]
            ra, rb = a["ysf"] / a["xsf"], b["ysf"] / b["xsf"]
            rows.append((dx, dy, ra - rb, not m and bool(note)))
            print(f"{w:10s} seed {s:2d}: dX {dx:+.2f} dY {dy:+.2f} uT, ratio {ra:.3f} / {rb:.3f} {pitch}")
        if rows:
            med = statistics.median
            print(f"{w:10s} median |dX| {med(abs(r[0]) for r in rows):.2f} (signed {med(r[0] for r in rows):+.2f}),"
                  f" |dY| {med(abs(r[1]) for r in rows):.2f} (signed {med(r[1] for r in rows):+.2f}),"
                  f" |ratio diff| {med(abs(r[2]) for r in rows):.3f}"
                  + (f", pitch not levelled {sum(r[3] for r in rows)} of {len(rows)}" if not ours else ""))


if __name__ == "__main__":
    if len(sys.argv) < 3 or sys.argv[1] not in ("ours", "independent"):
        sys.exit("usage: centre_split.py ours|independent DIR [-2w]")
    main(*sys.argv[1:4])
