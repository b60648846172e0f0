#!/usr/bin/env python3
"""The operator calibration's heading error e(theta), walk by walk and seed, split by term and stage.

Per walk and seed: the walk's steps (outside its calibration circle) are processed twice with rotation and
declination 0, once with the operator's calibration (the session's own, as process finds it) and once with the
reference calibration (a clean lap of the same NavMote); the K walk likewise through the compass files
calibrate-k read its rotation with. With the rotations calibrate-k gave each:

  e_i = (h_op_i + rot_op) - (h_ref_i + rot_ref)         what the operator's calibration costs step i

is split as e(theta) = [D(theta) - D(theta_K)] + r_K, D = psi_op - psi_ref over the reference ring (theta: the
step's ring angle), D_K: D on the K walk's own steps, r_K = rot_op - rot_ref + D_K (what the rotation does not
read of the ring's error at the K walk: ~0 when both rotations see the same steps). D is Fourier-split into a
constant, one and two cycles per turn; the one cycle into the ring centre's X (sensor forward: the circle's pitch)
and Y (sideways) offsets against the reference, X again into the centre before CircleRefit.pitch levelled it and
the levelling's shift (summary.json's note). Every term is evaluated as the walk sees it: term(theta_i) -
term(theta_K). Printed per walk and seed: mean e and median |e| (numeric), the model's mean (D from the ring process
used, the rotation's term from the K walk through the compass file: numeric less model is that file's ring less
process's at theta_K, calibrate-compass preparing at the default K, process at the calibrated one), then per term the
mean over the walk's steps; then per walk the median over seeds of |mean| of each.

  java -jar netconsole/target/netconsole.jar accuracy --seeds 8 --no-tracks --lowerback-trials 0 \
      --walks letter-n,letter-d,building,circle --work DIR 2> DIR.log
  python3 tools/heading/cycle_split.py ours JAR DIR DIR.log
  MAVEN_OPTS=-Djava.io.tmpdir=T mvn -B -q -pl e2e -am test -DskipTests -Dmeasure=IndependentMeasure \
      -Dmeasure.args=walks -Dmeasure.keep=true -Dindependent.verbose=true > OUT
  python3 tools/heading/cycle_split.py independent JAR T/IndependentMeasureNNN OUT
"""
import csv
import glob
import json
import math
import os
import re
import statistics
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

TMP = os.environ.get("SPLIT_TMP", "/tmp/cycle_split")


def wrap(d):
    return (d + 180) % 360 - 180


def run(jar, cap, out, k, cal=None):
    if not os.path.exists(os.path.join(out, "summary.json")):
        args = ["java", "-jar", jar, "process", cap, "--out", out, "--rotation", "0", "--declination", "0"]
        if k:
            args += ["--k", str(k)]
        if cal:
            args += ["--calibration", cal]
        subprocess.run(args, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    s = json.load(open(os.path.join(out, "summary.json")))["sessions"]
    sess = max(s, key=lambda x: x["steps"]["total"])
    rows = list(csv.DictReader(open(os.path.join(out, sess["file"] + ".csv"))))[1:]
    span = sess.get("calibration", {}).get("walk_s") or [math.nan, math.nan]
    steps = [(float(r["t_s"]), float(r["heading_deg"])) for r in rows
             if r["interpolated"] == "false" and not (span[0] <= float(r["t_s"]) <= span[1])]
    return sess, steps


def load(p):
    return json.load(open(p))


def apply(c, hx, hy):
    return c["xsf"] * hx + c.get("xy", 0) * hy + c["xoff"], c.get("xy", 0) * hx + c["ysf"] * hy + c["yoff"]


def invert(c, x, y):
    a, b, d = c["xsf"], c.get("xy", 0), c["ysf"]
    x, y = x - c["xoff"], y - c["yoff"]
    det = a * d - b * b
    return (d * x - b * y) / det, (-b * x + a * y) / det


def D(cop, cref, theta, r):
    hx, hy = invert(cref, r * math.cos(theta), r * math.sin(theta))
    x, y = apply(cop, hx, hy)
    return wrap(math.degrees(math.atan2(y, x)) - math.degrees(theta))


def fourier(f):
    n = 360
    th = [2 * math.pi * i / n for i in range(n)]
    v = [f(t) for t in th]
    c0 = sum(v) / n
    a = [[2 / n * sum(v[i] * math.cos(m * th[i]) for i in range(n)),
          2 / n * sum(v[i] * math.sin(m * th[i]) for i in range(n))] for m in (1, 2)]
    return c0, a


def cyc(a, m, t):
    return a[m - 1][0] * math.cos(m * t) + a[m - 1][1] * math.sin(m * t)


def centre_in(cref, c):
    cx, cy = invert(c, 0, 0)
    return apply(cref, cx, cy)


def robust_mean(v):
    med = statistics.median(v)
    keep = [x for x in v if abs(x - med) < 5]
    return sum(keep) / len(keep)


def split(jar, tag, cap, kcap, cop_file, cref_file, rot_op, rot_ref, k):
    base = os.path.join(TMP, tag)
    sess, op = run(jar, cap, base + "-op", k)
    _, ref = run(jar, cap, base + "-ref", k, cref_file)
    _, kop = run(jar, kcap, base + "-kop", k, cop_file)
    _, kref = run(jar, kcap, base + "-kref", k, cref_file)
    md = sess["magnetic_disturbances"]
    r = md["reference_field_ut"] * math.cos(math.radians(md["reference_dip_deg"]))
    cal = sess["calibration"]
    cref = load(cref_file)
    m = re.search(r"pitched ([+-][\d.]+) deg .*?(\d+) heading sectors\): centre ([+-][\d.]+) uT", cal["note"])
    shift = float(m.group(3)) if m else 0.0
    pre = dict(cal, xoff=cal["xoff"] + cal["xsf"] * shift, yoff=cal["yoff"] + cal.get("xy", 0) * shift)
    refd = dict(zip((t for t, _ in ref), (h for _, h in ref)))
    e, th = [], []
    for t, h in op:
        if t in refd:
            e.append(wrap(h + rot_op - refd[t] - rot_ref))
            th.append(math.radians(refd[t]))
    kd = dict(kref)
    dk = [wrap(h - kd[t]) for t, h in kop if t in kd]
    thk = math.radians(statistics.median(h for _, h in kref)) if kref else 0.0
    # K walk: its straight leg's steps (the median heading's neighbourhood)
    thk = math.atan2(sum(math.sin(math.radians(h)) for _, h in kref if abs(wrap(h - math.degrees(thk))) < 30),
                     sum(math.cos(math.radians(h)) for _, h in kref if abs(wrap(h - math.degrees(thk))) < 30))
    dK = robust_mean(dk) if dk else 0.0
    rK = wrap(rot_op - rot_ref + dK)
    c0, a = fourier(lambda t: D(cal, cref, t, r))
    dx, dy = centre_in(cref, cal)
    dxp, _ = centre_in(cref, pre)

    def walkmean(f):
        return sum(f(t) - f(thk) for t in th) / len(th)

    one = walkmean(lambda t: cyc(a, 1, t))
    two = walkmean(lambda t: cyc(a, 2, t))
    # a centre (dx, dy) off the reference's, seen from a ring of radius r: psi_op - psi_ref = (dx sin - dy cos) / r
    cx = walkmean(lambda t: math.degrees(dx * math.sin(t) / r))
    cy = walkmean(lambda t: math.degrees(-dy * math.cos(t) / r))
    lev = walkmean(lambda t: math.degrees((dx - dxp) * math.sin(t) / r))
    model = walkmean(lambda t: D(cal, cref, t, r)) + rK
    return {
        "mean": sum(e) / len(e), "medabs": statistics.median(abs(x) for x in e), "model": model,
        "one": one, "two": two, "rK": rK, "cX": cx, "cY": cy, "lev": lev, "preX": cx - lev,
        "dX": dx, "dY": dy, "shift": shift, "sectors": int(m.group(2)) if m else 0,
        "thK": math.degrees(thk), "c0": c0, "a1": math.hypot(*a[0]), "a2": math.hypot(*a[1]), "n": len(e),
    }


KEYS = ["mean", "model", "one", "two", "rK", "cX", "cY", "preX", "lev"]


def report(rows):
    for w, items in rows.items():
        for s, d in items:
            print(f"{w:10s} seed {s:2d}: e mean {d['mean']:+.2f} med|e| {d['medabs']:.2f} (model {d['model']:+.2f})"
                  f" | one {d['one']:+.2f} two {d['two']:+.2f} rK {d['rK']:+.2f} | centre X {d['cX']:+.2f}"
                  f" (before levelling {d['preX']:+.2f}, levelling {d['lev']:+.2f}) Y {d['cY']:+.2f}"
                  f" | dX {d['dX']:+.2f} dY {d['dY']:+.2f} uT shift {d['shift']:+.2f} ({d['sectors']} sectors)"
                  f" thK {d['thK']:.0f} a1 {d['a1']:.2f} a2 {d['a2']:.2f}")
        med = statistics.median
        print(f"{w:10s} median over seeds of |.|: " + ", ".join(
            f"{k} {med(abs(d[k]) for _, d in items):.2f}" for k in KEYS + ["medabs"])
            + " | signed: " + ", ".join(f"{k} {med(d[k] for _, d in items):+.2f}" for k in KEYS))


def ours(jar, d, log):
    text = open(log).read()
    trials = {}
    for m in re.finditer(r"^(\S+) seed (\d+): K ([\d.]+) rot ([+-]?[\d.]+)", text, re.M):
        trials[(m.group(1), int(m.group(2)))] = (float(m.group(3)), float(m.group(4)))
    jobs = []
    for (name, s), (k, rot) in trials.items():
        if name.endswith("-ref") or (name + "-ref", s) not in trials:
            continue
        jobs.append((name, s, (jar, f"ours-{name}-{s}", f"{d}/{name}-{s}.uart", f"{d}/{name}-k-{s}.uart",
                               f"{d}/{name}-{s}-compass.json", f"{d}/{name}-ref-{s}-compass.json", rot,
                               trials[(name + "-ref", s)][1], k)))
    return jobs


def independent(jar, d, log):
    text = open(log).read()
    kr = {m.group(1): (float(m.group(2)), float(m.group(3)))
          for m in re.finditer(r"^\s+(\S+): K ([\d.]+) rot ([+-]?[\d.Ee-]+)", text, re.M)}
    jobs = []
    for tag, (k, rot) in kr.items():
        if "-ref" in tag:
            continue
        rtag = tag.replace("-2w", "") + "-ref" + ("-2w" if tag.endswith("-2w") else "")
        if rtag not in kr:
            continue
        w, s = re.match(r"([a-z_]+?)(\d+)", tag).groups()
        jobs.append((w, int(s), (jar, f"ind-{tag}", f"{d}/{tag}/relay.uart", f"{d}/{tag}-k/k-walk/relay.uart",
                                 f"{d}/{tag}/compass.json", f"{d}/{rtag}/compass.json", rot, kr[rtag][1], k)))
    return jobs


def main(mode, jar, d, log):
    os.makedirs(TMP, exist_ok=True)
    jobs = (ours if mode == "ours" else independent)(jar, d, log)
    with ThreadPoolExecutor(2) as ex:
        res = list(ex.map(lambda j: split(*j[2]), jobs))
    rows = {}
    for (w, s, _), r in zip(jobs, res):
        rows.setdefault(w, []).append((s, r))
    for w in rows:
        rows[w].sort()
    report(rows)


if __name__ == "__main__":
    if len(sys.argv) != 5 or sys.argv[1] not in ("ours", "independent"):
        sys.exit("usage: cycle_split.py ours|independent JAR DIR LOG")
    main(*sys.argv[1:5])
