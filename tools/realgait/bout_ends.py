#!/usr/bin/env python3
"""Gait initiation and termination at the NavMote's lines (issue 12, docs/ACCURACY.md "Branch ends13").

Per bout that starts (and, for the closing pair, ends) standing: the standing level (median az of the lines
0.5-2.5 s before the first heel strike, at least 0.5 s of them; 1.5-3.5 s after the last one for the end), and in mg
over it
- first: the first heel strike's maximum (largest 'M' within 0.45 s after the first IC) and its pair's swing
  (that maximum less the smallest 'm' before the second IC + 0.2 s);
- walk: the same for the bout's inner heel strikes (IC 2 .. n-1), median;
- closing: the pair after the last IC (largest 'M' within 0.45 s after it, smallest 'm' within 1.2 step
  periods after that maximum).
Printed as rise over standing and as shares of the walk's median maximum rise / pair swing.

Usage:
  bout_ends.py real DIR                 converted trials (DIR/NAME.jsonl + NAME.json, any converter)
  bout_ends.py sim DIR...               simulator runs (DIR/truth.json with its lines, DIR/capture.uart decoded by
                                        `netconsole decode` into DIR/lines.jsonl first)
Reference stride lengths (mobgap INDIP / stereophotogrammetry) are printed by `bout_ends.py strides LAB_DIR`.
"""
import glob
import json
import os
import statistics
import struct
import sys

EXFIL = 0x34


def lines_of(jsonl, navmote=None):
    """(t_s, kind, az_mg) of the EXFIL lines in a JSON Lines dump, deduplicated by lineSeq, at 30 Hz."""
    seen = {}
    rate = 30.0
    for row in open(jsonl):
        o = json.loads(row)
        if o.get('am') != EXFIL:
            continue
        p = bytes.fromhex(o['payload'])
        if len(p) < 24:
            continue
        nav, = struct.unpack_from('<H', p, 2)
        if navmote is not None and nav != navmote:
            continue
        seq, = struct.unpack_from('<H', p, 6)
        line = p[8:24]
        kind = chr(line[0])
        tick = line[1] | line[2] << 8 | line[3] << 16
        if kind == 'H':
            rate = struct.unpack_from('<H', line, 6)[0] / 100.0
            continue
        if kind not in 'Mm':
            continue
        az, = struct.unpack_from('<h', line, 8)
        seen[(seq, tick)] = (tick, kind, az)
    out = sorted(seen.values())
    return [(tick / rate, kind, az) for tick, kind, az in out]


def extreme(lines, kind, t0, t1, pick):
    vals = [(az, t) for t, k, az in lines if k == kind and t0 <= t < t1]
    return pick(vals) if vals else None


def standing(lines, t0, t1):
    vals = [az for t, _, az in lines if t0 <= t < t1]
    return statistics.median(vals) if len(vals) >= 3 else None


def bout(lines, ics, stand_before=None, stand_after=None):
    """The measures of one bout with initial contacts ics (at least 4)."""
    period = statistics.median([b - a for a, b in zip(ics, ics[1:])])

    def pair(k):
        mx = extreme(lines, 'M', ics[k], ics[k] + 0.45, max)
        if mx is None:
            return None
        nxt = ics[k + 1] + 0.2 if k + 1 < len(ics) else mx[1] + 1.2 * period
        mn = extreme(lines, 'm', mx[1], nxt, min)
        return (mx[0], mn[0] if mn else None)

    r = {}
    if stand_before is not None:
        r['stand0'] = stand_before
    if stand_after is not None:
        r['stand1'] = stand_after
    inner = [pair(k) for k in range(1, len(ics) - 1)]
    inner = [p for p in inner if p and p[1] is not None]
    if not inner:
        return None
    ref = stand_before if stand_before is not None else stand_after
    r['walk_max'] = statistics.median([p[0] - ref for p in inner]) if ref is not None else None
    r['walk_swing'] = statistics.median([p[0] - p[1] for p in inner])
    r['first'] = pair(0) if stand_before is not None else None
    if stand_before is not None:
        # the fall before the first heel strike: the deepest minimum in the 0.6 s before it, against the walk's dips
        pre = extreme(lines, 'm', ics[0] - 0.6, ics[0] + 0.1, min)
        r['pre'] = pre[0] - stand_before if pre else None
        r['walk_dip'] = statistics.median([p[1] - stand_before for p in inner])
    r['closing'] = pair(len(ics) - 1) if stand_after is not None else None
    return r


def fmt(r):
    out = []
    if r.get('pre') is not None:
        out.append(f"fall before {r['pre']:+.0f} mg ({r['pre'] / r['walk_dip']:.2f} of walk's dips {r['walk_dip']:+.0f})")
    for key, stand in (('first', 'stand0'), ('closing', 'stand1')):
        p = r.get(key)
        if not p or p[1] is None:
            out.append(f'{key} -')
            continue
        rise = p[0] - r[stand]
        out.append(
            f"{key} rise {rise:+.0f} mg ({rise / r['walk_max']:.2f} of walk's {r['walk_max']:+.0f}), "
            f"swing {p[0] - p[1]:.0f} ({(p[0] - p[1]) / r['walk_swing']:.2f} of {r['walk_swing']:.0f})"
            if r['walk_max'] else f'{key} swing {(p[0] - p[1]) / r["walk_swing"]:.2f}')
    return '; '.join(out)


def real(data):
    firsts, closings = [], []
    for ref_file in sorted(glob.glob(os.path.join(data, '*.json'))):
        name = os.path.basename(ref_file)[:-5]
        ref = json.load(open(ref_file))
        lines = lines_of(os.path.join(data, name + '.jsonl'))
        if not lines:
            continue
        end = lines[-1][0]
        bouts = ref['bouts']
        for i, b in enumerate(bouts):
            ics = b['ics']
            if len(ics) < 5:
                continue
            prev_end = bouts[i - 1]['ics'][-1] if i > 0 else -1e9
            next_start = bouts[i + 1]['ics'][0] if i + 1 < len(bouts) else 1e9
            # standing: up to 2 s before the 0.5 s ahead of the first IC, at least 0.5 s of it (UNISS starts walking
            # 0.4-2.6 s into its recordings)
            t0 = max(0.1, prev_end + 1.5, ics[0] - 2.5)
            s0 = standing(lines, t0, ics[0] - 0.5) if ics[0] - 0.5 - t0 >= 0.5 else None
            s1 = (standing(lines, ics[-1] + 1.5, ics[-1] + 3.5)
                  if next_start - ics[-1] > 4.0 and end - ics[-1] > 3.5 else None)
            r = bout(lines, ics, s0, s1)
            if r is None:
                continue
            print(f'{name} bout {i} ({len(ics)} ICs, {ics[0]:.2f}-{ics[-1]:.2f} s): {fmt(r)}')
            collect(r, firsts, closings)
    summary(firsts, closings)


def collect(r, firsts, closings):
    if r.get('first') and r['first'][1] is not None and r['walk_max']:
        p = r['first']
        firsts.append(((p[0] - r['stand0']) / r['walk_max'], (p[0] - p[1]) / r['walk_swing'], p[0] - r['stand0'],
                       r['pre'] / r['walk_dip'] if r.get('pre') is not None and r['walk_dip'] < 0 else float('nan')))
    if r.get('closing') and r['closing'][1] is not None:
        p = r['closing']
        closings.append(((p[0] - p[1]) / r['walk_swing'],))


def summary(firsts, closings):
    def rng(xs):
        xs = sorted(xs)
        return f'{xs[0]:.2f}..{xs[-1]:.2f} (median {statistics.median(xs):.2f}, n {len(xs)})' if xs else '-'

    print(f'FIRST heel strike: rise/walk max {rng([f[0] for f in firsts])}, pair swing/walk {rng([f[1] for f in firsts])}, '
          f'rise mg {rng([f[2] for f in firsts])}, fall before/walk dip {rng([f[3] for f in firsts if f[3] == f[3]])}')
    print(f'CLOSING pair swing/walk {rng([c[0] for c in closings])}')


def sim(dirs):
    firsts, closings = [], []
    for d in dirs:
        truth = json.load(open(os.path.join(d, 'truth.json')))
        lines = lines_of(os.path.join(d, 'lines.jsonl'))
        steps = truth['steps']
        stops = truth['stops']
        bouts = []
        cur = []
        for s in steps:
            cur.append(s['tStartS'])
            if s['closing']:
                bouts.append(cur)
                cur = []
        for i, ics in enumerate(bouts):
            if len(ics) < 5:
                continue
            # standing before: the stand that ends just before this bout, if 2.5 s or longer
            s0 = s1 = None
            for st in stops:
                if abs(st['tEndS'] - ics[0]) < 1.0 and st['tEndS'] - st['tStartS'] >= 2.5:
                    s0 = standing(lines, st['tEndS'] - 2.5, st['tEndS'] - 0.7)
                if 0 < st['tStartS'] - ics[-1] < 1.5 and st['tEndS'] - st['tStartS'] >= 3.0:
                    s1 = standing(lines, st['tStartS'] + 1.0, st['tEndS'] - 0.6)
            r = bout(lines, ics, s0, s1)
            if r is None:
                continue
            print(f'{d} bout {i} ({len(ics)} ICs, {ics[0]:.2f}-{ics[-1]:.2f} s): {fmt(r)}')
            collect(r, firsts, closings)
    summary(firsts, closings)


def strides(lab):
    import numpy as np
    import scipy.io as sio
    for mat in sorted(glob.glob(os.path.join(lab, '*', '*', 'data.mat'))):
        sub = ''.join(mat.split(os.sep)[-3:-1])
        m = sio.loadmat(mat, squeeze_me=True, struct_as_record=False)['data'].TimeMeasure1
        for test in m._fieldnames:
            t = getattr(m, test)
            for trial in t._fieldnames:
                for system in ('INDIP', 'Stereophoto'):
                    wbs = getattr(getattr(t, trial).Standards, system).MicroWB
                    for w in [wbs] if hasattr(wbs, '_fieldnames') else list(np.atleast_1d(wbs)):
                        sl = np.atleast_1d(np.asarray(w.Stride_Length, dtype=float))
                        sl = sl[np.isfinite(sl)]
                        if len(sl) < 4:
                            continue
                        med = float(np.median(sl[1:-1]))
                        print(f'{sub}-{test}-{trial} {system}: {len(sl)} strides, first {sl[0] / med:.2f}, '
                              f'last {sl[-1] / med:.2f} of the median {med:.2f} m')


if __name__ == '__main__':
    mode = sys.argv[1]
    if mode == 'real':
        real(sys.argv[2])
    elif mode == 'sim':
        sim(sys.argv[2:])
    else:
        strides(sys.argv[2])
