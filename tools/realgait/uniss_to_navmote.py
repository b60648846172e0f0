#!/usr/bin/env python3
"""Real lower-back walks with U-turns as NavMote lines (issue 12 section 3).

Reads the UNISS-UNIGE recordings published in
github.com/bckxpsq/Gait-Temporal-Parameters-Estimation-on-Accelerometry-Data-in-Hemiplegic-Subjects
(Attachments/01_data, MIT licence): APDM Opal sensors on the lower back (L4-S2) and on both shanks, 128 Hz,
accelerometer (g), gyroscope (deg/s) and magnetometer (uT) already in the anatomical frame (x vertical, y
medio-lateral, z antero-posterior); subjects S001-S010 healthy elderly, S021-S029 post-stroke (S011-S020:
Parkinson's disease, no walkway data). Each subject stands with the feet together for a few seconds, then walks
back and forth along a 12 m walkway for about a minute (a U-turn every 10 m), with a GAITRite mat in its middle.

Writes per subject <name>.jsonl (the session as a NetConsole JSON Lines dump, readable by `netconsole process`)
and <name>.json (the reference). Conversion as in mobgap_to_navmote.py (polyphase resampling to 30 Hz, NavMote
body frame X forward / Y right / Z down, gravity-positive mg, the firmware's extremum rule), except that the
recording's own magnetometer is used (uT to 10 nT units). The Parkinson's subjects S011-S020 walked the same
protocol without the mat: their trials carry the shank reference alone (population "Parkinson", no "mat_check").

Reference footsteps: the GAITRite mat sees only the straight middle of each pass, so the whole trial's
footsteps (first toe-off to last heel strike: U-turns, pivot steps, the first and last steps included) are the
mid-swing peaks of the shanks' sagittal angular velocity (8 Hz low-pass, peaks over 30 deg/s at least 0.5 s
apart per leg; the heel strike is the minimum after it), the classic shank-gyroscope method (Aminian 2002,
Salarian 2004; Trojaniello 2014 on this data set). Checked against the mat: the GAITRite initial contacts with a
shank heel strike within 0.2 s (the json's "mat_check": all for the healthy elderly, 36-57 of 43-59 after a stroke),
and the other way: within each pass over the mat the shank
heel strikes should number about the mat's contacts ("shank_ics_on_mat" against "gaitrite_ics"; the shank finds 0.9-1.0
of them, the mat's first and last contacts lying at its edges). S023 has 85 against 59: a paretic shank's second
swing peak makes extra footsteps there (right 103 swings, left 55): alternated() merges them (158 -> 109 footsteps);
S012 (Parkinson's, left 88 against right 58) likewise (146 -> 116).

Usage: uniss_to_navmote.py DATA_DIR OUT_DIR   (DATA_DIR: Attachments/01_data). Needs numpy and scipy.
"""
import os
import sys

import numpy as np
import scipy.io as sio
from scipy.signal import butter, filtfilt, find_peaks, resample_poly

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mobgap_to_navmote import FS, navmote_lines, run, write_trial  # noqa: E402

SWING_MIN_DPS = 30.0


def shank_footsteps(mimu, fs):
    """(mid-swing time, heel-strike time, leg) of every footstep, in time order."""
    b, a = butter(4, 8.0 / (fs / 2))
    out = []
    for leg in ('RightShank', 'LeftShank'):
        g = filtfilt(b, a, np.asarray(mimu[leg]['gyr'], float)[:, 1])
        if np.percentile(g, 0.5) < -np.percentile(g, 99.5):
            g = -g  # mid-swing is the largest sagittal rotation of either sign
        peaks, _ = find_peaks(g, height=SWING_MIN_DPS, distance=int(0.5 * fs))
        for p in peaks:
            m = p + int(np.argmin(g[p:p + int(0.4 * fs)]))
            out.append((p / fs, m / fs, leg[0]))
    return sorted(out)


def alternated(steps):
    """Feet alternate: when one leg has over 10 % more swings than the other (S012, S023: a paretic or shuffling
    shank's second peak), two swings of that leg with none of the other leg between them and closer than 0.7 of the
    stride (the larger leg median) are one swing. Balanced trials are left as they are."""
    legs = {leg: [s[0] for s in steps if s[2] == leg] for leg in 'RL'}
    if abs(len(legs['R']) - len(legs['L'])) <= 0.1 * min(len(legs['R']), len(legs['L'])):
        return steps
    stride = max(float(np.median(np.diff(legs[leg]))) for leg in 'RL')
    out = []
    for s in steps:
        if out and out[-1][2] == s[2] and s[0] - out[-1][0] < 0.7 * stride:
            continue  # the first peak of a swing keeps its heel strike search window's start
        out.append(s)
    return out


def mat_passes(mat):
    """The mat's contacts grouped by pass (over 2.5 s between two contacts: the subject turned at the walkway's end)."""
    passes = [[mat[0]]]
    for x in mat[1:]:
        if x - passes[-1][-1] > 2.5:
            passes.append([x])
        else:
            passes[-1].append(x)
    return passes


def navmote_samples(acc_g, mag_ut, fs):
    up, down = 15, 64  # 128 Hz -> 30 Hz
    assert fs * up / down == FS
    acc = resample_poly(acc_g, up, down, axis=0)
    mag = resample_poly(mag_ut, up, down, axis=0)
    s = np.empty((len(acc), 6), dtype=np.int64)
    s[:, 0] = np.round(-acc[:, 2] * 1000)
    s[:, 1] = np.round(-acc[:, 1] * 1000)
    s[:, 2] = np.round(acc[:, 0] * 1000)
    s[:, 0:3] = np.clip(s[:, 0:3], -2000, 2000)
    s[:, 3] = np.round(mag[:, 2] * 100)
    s[:, 4] = np.round(mag[:, 1] * 100)
    s[:, 5] = np.round(-mag[:, 0] * 100)
    return s


def main(data, out_dir):
    os.makedirs(out_dir, exist_ok=True)
    mats = {}
    for pop in ('Elderly', 'Stroke'):
        p = os.path.join(data, f'GaitRite-{pop}.mat')
        mats[pop] = sio.loadmat(p, squeeze_me=True, simplify_cells=True)['GaitRite']
    subjects = [(f'S{i:03d}', 'Elderly', i - 1) for i in range(1, 11)] + \
               [(f'S{i:03d}', 'Parkinson', None) for i in range(11, 21)] + \
               [(f'S{i:03d}', 'Stroke', i - 21) for i in range(21, 30)]
    session = 1
    for name, pop, idx in subjects:
        path = os.path.join(data, f'{name}-dataMIMU.mat')
        if not os.path.exists(path) or (idx is not None and idx >= len(mats[pop])):
            print(f"UNISS-{name} ({pop}): no recording" + ("" if os.path.exists(path) else f" ({path} missing)"))
            continue
        mimu = sio.loadmat(path, squeeze_me=True, simplify_cells=True)['MIMU']
        fs = int(mimu['Fs'])
        lb = mimu['LowerBack']
        samples = navmote_samples(np.asarray(lb['acc'], float), np.asarray(lb['mag'], float), fs)
        lines = navmote_lines(samples, session)
        raw = shank_footsteps(mimu, fs)
        steps = alternated(raw)
        ics = [round(s[1], 3) for s in steps]
        legs = {leg: sum(1 for s in steps if s[2] == leg) for leg in 'RL'}
        ref = {"trial": f"UNISS-{name}", "population": pop,
               "source": "bckxpsq/Gait-Temporal-Parameters-Estimation-on-Accelerometry-Data-in-Hemiplegic-Subjects "
                         "(MIT), UNISS-UNIGE, APDM Opal lower back and shanks, GAITRite",
               "navmote": 0x8010, "session": session, "rate_hz": FS, "duration_s": round(len(samples) / FS, 3),
               "bouts": [{"start": ics[0], "end": ics[-1], "ics": ics, "steps": len(ics)}],
               "reference_steps": len(ics), "shank_swings": legs,
               "shank_swings_before_alternation": len(raw)}
        check = "no mat"
        if idx is not None:
            mat = [float(x) for ic in mats[pop][idx]['Initial_Contact'] for x in np.atleast_1d(ic)]
            matched = sum(1 for x in mat if any(abs(x - y) <= 0.2 for y in ics))
            on_mat = sum(1 for p in mat_passes(sorted(mat)) for x in ics if p[0] - 0.1 <= x <= p[-1] + 0.1)
            ref["mat_check"] = {"gaitrite_ics": len(mat), "matched_within_0.2s": matched, "shank_ics_on_mat": on_mat}
            check = f"mat {matched}/{len(mat)} matched, {on_mat} shank footsteps on the mat"
        write_trial(out_dir, f'UNISS-{name}', lines, session, ref)
        print(f"UNISS-{name} ({pop}): {len(samples) / FS:.1f} s, {len(lines)} lines, {len(ics)} footsteps "
              f"(right {legs['R']}, left {legs['L']}), {check}")
        session += 1


if __name__ == '__main__':
    run(sys.argv, "usage: uniss_to_navmote.py DATA_DIR OUT_DIR", main)
