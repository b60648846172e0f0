package org.netconsole.core.step;

import java.util.Arrays;

/** Fixed-size window with a median; small windows, so sorting a copy is cheap. */
final class Ring {
    private final double[] v;
    private final double[] scratch;
    private int n;
    private int next;
    private double cached = Double.NaN;
    private boolean dirty;

    Ring(int size) {
        v = new double[size];
        scratch = new double[size];
    }

    void add(double x) {
        v[next] = x;
        next = (next + 1) % v.length;
        n = Math.min(n + 1, v.length);
        dirty = true;
    }

    int size() {
        return n;
    }

    void clear() {
        n = 0;
        next = 0;
        cached = Double.NaN;
        dirty = false;
    }

    /** Median of the window; recomputed only after a change (most windows change once per step). */
    double median() {
        if (dirty) {
            System.arraycopy(v, 0, scratch, 0, n);
            Arrays.sort(scratch, 0, n);
            cached = n % 2 == 1 ? scratch[n / 2] : (scratch[n / 2 - 1] + scratch[n / 2]) / 2;
            dirty = false;
        }
        return cached;
    }
}
