package org.netconsole.core.step;

import java.util.Arrays;
import java.util.Objects;

/**
 * A growable list of ints, for the candidate indices the detector's passes accept: no boxed {@code Integer} each (a
 * day's walk accepts 270,000, and each pass that rewrites them made as many again).
 */
final class IntList {
    private int[] a;
    private int size;

    IntList() {
        this(16);
    }

    IntList(int capacity) {
        a = new int[Math.max(1, capacity)];
    }

    int size() {
        return size;
    }

    boolean isEmpty() {
        return size == 0;
    }

    int get(int i) {
        return a[Objects.checkIndex(i, size)];
    }

    /** Replaces entry {@code i} with {@code v}; returns what it held. */
    int set(int i, int v) {
        int old = a[Objects.checkIndex(i, size)];
        a[i] = v;
        return old;
    }

    void add(int v) {
        if (size == a.length) {
            a = Arrays.copyOf(a, 2 * size);
        }
        a[size++] = v;
    }
}
