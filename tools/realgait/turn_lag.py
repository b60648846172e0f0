#!/usr/bin/env python3
"""Where a row's heading sits against its chord while turning, on real lower backs (issue 12; docs/ACCURACY.md
"Branch turn15").

A row's heading is read from four extrema (the previous step's minimum, its own maximum and minimum, the next step's
maximum), each line's magnetometer an 8-sample mean ending at its tick (centred 3.5 samples before it); the
trajectory puts the row's two points at the ticks of its minima, so what the map and path RMS see is the chord
between them. Turning at omega the four read the heading omega * lag further round than that chord, with
    lag = mean(tMin(g-1), tMax(g), tMin(g), tMax(g+1)) - 3.5 - (tMin(g-1) + tMin(g)) / 2      (samples)
("span centring" takes omega * lag back out, omega from the neighbouring steps). Both generators walk the pelvis's
stride-mean yaw along the path's tangent; whether that model and the extrema's phases hold is what this measures on
UNISS-UNIGE (APDM Opal on L4-S2 with a gyroscope, 12 m walkway, U-turns):
- the extrema ticks of the firmware rule on the recording (as uniss_to_navmote.py), the steps netconsole finds
  (`process`'s CSV: the minima it paired);
- the pelvis yaw from the gyroscope (its rate about the 2 s mean of gravity, integrated);
- per stride slot E = the mean of the 8-sample mean yaw at the four lines, C = the mean yaw between the two minima's
  ticks (the chord's direction when the pelvis's mean yaw over a step is the direction walked; the stride swing
  alternates from step to step and cancels in a mean), omega from the neighbouring steps' C (same foot: no swing).
Prints per trial the lag's median and a (the share of a step from the minimum to the next maximum), then per band of
turn rate the mean of E - C along the turn, of omega * lag, and what span centring leaves.

Usage: turn_lag.py JAR DATA_DIR CONVERTED_DIR WORK_DIR   (DATA_DIR: Attachments/01_data; CONVERTED_DIR:
uniss_to_navmote.py's output). Needs numpy and scipy.
"""
import bisect
import csv
import glob
import os
import subprocess
import sys

import numpy as np
import scipy.io as sio
from scipy.signal import resample_poly

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mobgap_to_navmote import FS, extrema  # noqa: E402
from uniss_to_navmote import navmote_samples  # noqa: E402

UP, DOWN = 15, 64  # 128 Hz -> 30 Hz, as the converter


def pelvis_yaw(lb):
    """Yaw, deg, at 30 Hz: the gyroscope's rate about gravity's 2 s mean, less its first second, integrated."""
    g30 = resample_poly(np.asarray(lb['gyr'], float), UP, DOWN, axis=0)
    a30 = resample_poly(np.asarray(lb['acc'], float), UP, DOWN, axis=0)
    k = 2 * FS
    up = np.array([np.convolve(a30[:, j], np.ones(k) / k, mode='same') for j in range(3)]).T
    up /= np.linalg.norm(up, axis=1)[:, None]
    rate = np.sum(g30 * up, axis=1)
    rate -= np.median(rate[:FS])
    return np.cumsum(rate) / FS


def slots(jar, lb, jsonl, work):
    """(omega deg/s, lag samples, E - C deg, a) per stride slot of one trial."""
    fs = 128
    samples = navmote_samples(np.asarray(lb['acc'], float), np.asarray(lb['mag'], float), fs)
    yaw = pelvis_yaw(lb)
    ymean = np.convolve(yaw, np.ones(8) / 8, mode='full')[:len(yaw)]  # the 8-sample mean ending at a tick
    ticks = {t: kind for kind, t, _ in extrema(samples)}
    maxt = sorted(t for t, kind in ticks.items() if kind == 'M')
    subprocess.run(['java', '-jar', jar, 'process', jsonl, '--out', work], check=True, capture_output=True)
    rows = list(csv.DictReader(open(sorted(glob.glob(os.path.join(work, '*.csv')))[0])))
    mins = [int(round(float(r['t_s']) * FS)) for r in rows[1:] if r['interpolated'] == 'false']
    off = max(range(-10, 11), key=lambda o: sum(1 for m in mins if ticks.get(m + o) == 'm'))
    mins = [m + off for m in mins if ticks.get(m + off) == 'm']
    out = []
    for g in range(2, len(mins) - 2):
        mp, m0, m1, m2, mn = mins[g - 2:g + 3]
        if not all(8 <= b - a <= 30 for a, b in ((mp, m0), (m0, m1), (m1, m2), (m2, mn))):
            continue  # a stand or a lost step in the window: no stride slot
        x1 = maxt[bisect.bisect_left(maxt, m1) - 1]
        x2 = maxt[bisect.bisect_left(maxt, m2) - 1]
        if x1 <= m0 or x2 <= m1:
            continue
        lag = (m0 + x1 + m1 + x2) / 4 - 3.5 - (m0 + m1) / 2
        e = (ymean[m0] + ymean[x1] + ymean[m1] + ymean[x2]) / 4
        c = yaw[m0:m1].mean()
        omega = (yaw[m1:m2].mean() - yaw[mp:m0].mean()) / ((m2 + m1 - m0 - mp) / 2 / FS)
        out.append((omega, lag, e - c, (x1 - m0) / (m1 - m0)))
    return out


def main(jar, data, converted, work):
    every = []
    for i in list(range(1, 11)) + list(range(21, 30)):
        name = f'S{i:03d}'
        mat = os.path.join(data, f'{name}-dataMIMU.mat')
        jsonl = os.path.join(converted, f'UNISS-{name}.jsonl')
        if not (os.path.exists(mat) and os.path.exists(jsonl)):
            continue
        lb = sio.loadmat(mat, squeeze_me=True, simplify_cells=True)['MIMU']['LowerBack']
        s = slots(jar, lb, jsonl, os.path.join(work, name))
        every += s
        a = np.array(s)
        print(f'UNISS-{name}: {len(s)} stride slots, lag median {np.median(a[:, 1]):+.2f} samples, '
              f'a median {np.median(a[:, 3]):.2f}')
    a = np.array(every)
    for lo, hi in ((0, 10), (10, 30), (30, 60), (60, 1000)):
        sel = (np.abs(a[:, 0]) >= lo) & (np.abs(a[:, 0]) < hi)
        if not sel.any():
            continue
        sign = np.sign(a[sel, 0])
        err = a[sel, 2] * sign  # along the turn
        pred = a[sel, 0] * a[sel, 1] / FS * sign
        print(f'turn {lo}-{hi} deg/s: {sel.sum()} slots, lag median {np.median(a[sel, 1]):+.2f} samples; row less '
              f'chord along the turn mean {err.mean():+.2f} deg (median {np.median(err):+.2f}), omega * lag '
              f'{pred.mean():+.2f}, left after span centring {np.mean(err - pred):+.2f} (median '
              f'{np.median(err - pred):+.2f})')


if __name__ == '__main__':
    if len(sys.argv) != 5:
        sys.exit('usage: turn_lag.py JAR DATA_DIR CONVERTED_DIR WORK_DIR')
    main(*sys.argv[1:])
