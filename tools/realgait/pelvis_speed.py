#!/usr/bin/env python3
"""The pelvis's within-step speed swing on real lower backs, as the NavMote's lines see it (issue 12).

Reads the UNISS-UNIGE healthy elderly recordings (S001-S010; see uniss_to_navmote.py for the source and licence):
APDM Opal on the lower back, 128 Hz, accelerometer in the anatomical frame (x up, y medio-lateral, z forward;
specific force), and the GAITRite passes (initial contacts, stride velocity). Per straight pass over the mat:

- the forward velocity: the mean stride velocity of the mat plus the integral of the forward acceleration
  (mean removed, 0.5 Hz high-pass against drift), resampled as the NavMote's 30 Hz samples;
- the lines' extrema by the firmware's rule (mobgap_to_navmote.extrema), each one's 8-sample window (the
  samples its means are taken over): the window's mean of v^2 against the pass's (mean v)^2, per kind, and over a
  stride mean (weights 1/2, 1, 1, 1, 1/2 over five alternating extrema, as TiltCompensation) against the
  stride's (mean v)^2: the centripetal acceleration v^2 / r a stride mean carries, against the one from the mean
  speed;
- the forward acceleration's fundamental (step frequency, between consecutive contacts) against the vertical's:
  how far it leads (rad) and its amplitude ratio (FieldWalk's Subject.pf and fwd).

Usage: pelvis_speed.py DATA_DIR   (DATA_DIR: Attachments/01_data). Needs numpy and scipy.
"""
import os
import sys

import numpy as np
import scipy.io as sio
from scipy.signal import butter, filtfilt, resample_poly

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mobgap_to_navmote import extrema  # noqa: E402

G = 9.80665
STRIDE = np.array([0.5, 1, 1, 1, 0.5]) / 4


def subject(data, i, mat):
    m = sio.loadmat(os.path.join(data, f'S{i:03d}-dataMIMU.mat'), squeeze_me=True, simplify_cells=True)['MIMU']
    fs = int(m['Fs'])
    acc = np.asarray(m['LowerBack']['acc'], float)
    a30 = resample_poly(acc, 15, 64, axis=0)  # 128 -> 30 Hz
    s = np.zeros((len(a30), 6), dtype=np.int64)
    s[:, 0] = np.round(-a30[:, 2] * 1000)
    s[:, 1] = np.round(-a30[:, 1] * 1000)
    s[:, 2] = np.round(a30[:, 0] * 1000)
    ex = extrema(s)
    fwd = a30[:, 2] * G
    b, a = butter(2, 0.5 / 15, 'high')
    kinds = {'M': [], 'm': []}
    stride = []
    lead = []
    ratio = []
    t128 = np.arange(len(acc)) / fs
    for p in range(len(mat['Start'])):
        ics = np.atleast_1d(mat['Initial_Contact'][p])
        speed = float(np.mean(mat['Stride_Velocity'][p]))
        lo, hi = int((ics[0] - 1.0) * 30), int((ics[-1] + 1.0) * 30)
        f = fwd[lo:hi]
        v = speed + filtfilt(b, a, np.cumsum(f - f.mean()) / 30)
        ee = [e for e in ex if ics[0] + 0.3 <= e[1] / 30 <= ics[-1] - 0.3 and lo + 8 <= e[1] < hi]
        w = [(e[0], e[1] - lo, float(np.mean(v[e[1] - lo - 7:e[1] - lo + 1] ** 2))) for e in ee]
        for kind, _, v2 in w:
            kinds[kind].append(v2 / speed ** 2)
        for k in range(2, len(w) - 2):
            five = w[k - 2:k + 3]
            if any(five[j][0] == five[j + 1][0] for j in range(4)):
                continue
            mean_v = np.mean(v[five[0][1] - 7:five[-1][1] + 1])
            stride.append(np.dot(STRIDE, [x[2] for x in five]) / mean_v ** 2)
        for k in range(len(ics) - 1):
            sel = (t128 >= ics[k]) & (t128 < ics[k + 1])
            x = 2 * np.pi * (t128[sel] - ics[k]) / (ics[k + 1] - ics[k])
            cu = np.sum((acc[sel, 0] - acc[sel, 0].mean()) * np.exp(-1j * x))
            cf = np.sum((acc[sel, 2] - acc[sel, 2].mean()) * np.exp(-1j * x))
            lead.append(cf / cu / abs(cf / cu))
            ratio.append(abs(cf) / abs(cu))
    return speed, kinds, stride, np.angle(np.mean(lead)), float(np.median(ratio))


def main(data):
    mats = sio.loadmat(os.path.join(data, 'GaitRite-Elderly.mat'), squeeze_me=True, simplify_cells=True)['GaitRite']
    all_kinds = {'M': [], 'm': []}
    all_stride = []
    leads = []
    for i in range(1, 11):
        speed, kinds, stride, lead, ratio = subject(data, i, mats[i - 1])
        for k in all_kinds:
            all_kinds[k] += kinds[k]
        all_stride += stride
        leads.append(lead)
        print(f"S{i:03d} {speed:.2f} m/s: window v^2 / V^2 at maxima {np.median(kinds['M']):.3f}, minima "
              f"{np.median(kinds['m']):.3f}; stride mean {np.median(stride):.4f}; forward acceleration leads the "
              f"vertical by {lead:+.2f} rad, amplitude {ratio:.2f} of it")
    print(f"all: window v^2 / V^2 at maxima {np.median(all_kinds['M']):.3f}, minima {np.median(all_kinds['m']):.3f}; "
          f"stride mean {np.median(all_stride):.4f} (IQR {np.percentile(all_stride, 25):.4f}-"
          f"{np.percentile(all_stride, 75):.4f}); forward lead {min(leads):.2f}-{max(leads):.2f} rad")


if __name__ == '__main__':
    if len(sys.argv) != 2:
        sys.exit("usage: pelvis_speed.py DATA_DIR")
    main(sys.argv[1])
