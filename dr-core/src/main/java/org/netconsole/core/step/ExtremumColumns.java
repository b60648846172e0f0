package org.netconsole.core.step;

import java.util.AbstractList;
import java.util.Arrays;
import java.util.List;
import java.util.RandomAccess;

/**
 * An immutable list of extrema held as columns instead of one {@link Extremum} record each: a day's walk has
 * 700,000 candidate extrema, 84 bytes each as records and 33 here. Each channel is kept in line units (an int)
 * whenever that gives back its double bit for bit: an extremum made from lines is a sum of integer line units
 * times a constant ({@link ExtremumExtractor}), so every value of a session round-trips and {@link #get} returns
 * records equal to those that went in. A channel holding any other value (a test's, a NaN) is kept as doubles.
 */
public final class ExtremumColumns extends AbstractList<Extremum> implements RandomAccess {
    /** The least unit of each channel: a raw 8-sample sum's (a single line's value is 8 of them, exactly). */
    private static final double ACC_UNIT = Extremum.MS2_PER_MG / ExtremumExtractor.WINDOW;

    private static final double MAG_UNIT = Extremum.UT_PER_UNIT / ExtremumExtractor.WINDOW;
    private static final int SLICES = 8;
    private static final int SEQ_SLICE = 7;
    private static final ExtremumColumns EMPTY = new Builder(0).build();

    private final int size;
    private final int from; // entry i is the columns' from + i * step
    private final int step;
    private final boolean[] max;
    private final int entries; // in the columns (a view may show fewer)
    private final int slice; // each slice's length in the block: entries, or a builder's capacity a little above
    // one array of SLICES slices of entries: tick, the six channels in units, lineSeq - seqBase (a heap of 1 MB
    // regions holds a 1.4 MB array in two)
    private final int[] block;
    private final long seqBase;
    private final long[] seq; // null while lineSeq - seqBase fits the block
    private final Channel ax;
    private final Channel ay;
    private final Channel az;
    private final Channel mx;
    private final Channel my;
    private final Channel mz;

    private ExtremumColumns(Builder b) {
        b.trim();
        size = b.size;
        from = 0;
        step = 1;
        entries = b.size;
        slice = b.capacity;
        max = b.max;
        block = b.block;
        seqBase = b.seqBase;
        seq = b.seq;
        ax = b.ax;
        ay = b.ay;
        az = b.az;
        mx = b.mx;
        my = b.my;
        mz = b.mz;
        b.block = null; // the builder is spent: these are the columns now
    }

    private ExtremumColumns(ExtremumColumns c, int from, int step, int size) {
        this.size = size;
        this.from = from;
        this.step = step;
        max = c.max;
        entries = c.entries;
        slice = c.slice;
        block = c.block;
        seqBase = c.seqBase;
        seq = c.seq;
        ax = c.ax;
        ay = c.ay;
        az = c.az;
        mx = c.mx;
        my = c.my;
        mz = c.mz;
    }

    /** {@code list} as columns (itself if it is already). Throws NullPointerException on a null element, as List.copyOf. */
    public static ExtremumColumns copyOf(List<Extremum> list) {
        if (list instanceof ExtremumColumns c) {
            return c;
        }
        if (list.isEmpty()) {
            return EMPTY;
        }
        Builder b = new Builder(list.size());
        for (Extremum e : list) {
            b.add(e);
        }
        return b.build();
    }

    /**
     * Every other entry from {@code first} (0 or 1), sharing these columns: the maxima and minima of steps held as
     * one list, 2i the maximum and 2i+1 the minimum of step i.
     */
    public ExtremumColumns everyOther(int first) {
        if (from != 0 || step != 1 || size % 2 != 0) {
            throw new IllegalStateException("not a list of step pairs");
        }
        return new ExtremumColumns(this, first, 2, size / 2);
    }

    /**
     * The steps' extrema in one list, 2i the maximum and 2i+1 the minimum of step i: the columns both share when
     * they are {@link #everyOther} of one list, else a copy.
     */
    public static ExtremumColumns pairs(List<Extremum> maxima, List<Extremum> minima) {
        if (maxima instanceof ExtremumColumns a
                && minima instanceof ExtremumColumns b
                && a.block == b.block
                && a.step == 2
                && b.step == 2
                && a.from == 0
                && b.from == 1
                && a.size == b.size
                && a.entries == 2 * a.size) {
            return new ExtremumColumns(a, 0, 1, 2 * a.size);
        }
        Builder out = new Builder(2 * maxima.size());
        for (int i = 0; i < maxima.size(); i++) {
            out.add(maxima.get(i));
            out.add(minima.get(i));
        }
        return out.build();
    }

    @Override
    public Extremum get(int i) {
        int k = at(i);
        return new Extremum(
                max[k], block[k], seqAt(k), ax.get(k), ay.get(k), az.get(k), mx.get(k), my.get(k), mz.get(k));
    }

    // The accessors below are kept under C1's inlining limits (35 bytes of bytecode at the first level, a tenth less
    // each level deeper; a few slots of operand stack): every pass reads its columns through them, tens of millions
    // of calls in a day's session, and a call C1 did not inline costs more than what it does (PrintInlining shows
    // them). The same values, the same failures.
    private long seqAt(int k) {
        if (seq == null) {
            return seqInBlock(k);
        }
        return seq[k];
    }

    private long seqInBlock(int k) {
        return block[SEQ_SLICE * slice + k] + seqBase; // in this order the operand stack C1 allows an inlinee
    }

    private int at(int i) {
        if (i < 0 || i >= size) {
            throw outOfRange(i);
        }
        return from + i * step;
    }

    private IndexOutOfBoundsException outOfRange(int i) {
        return new IndexOutOfBoundsException("index " + i + " of " + size);
    }

    @Override
    public int size() {
        return size;
    }

    /** {@code get(i).max()} without making the record; likewise the other accessors. */
    public boolean max(int i) {
        return max[at(i)];
    }

    public int tick(int i) {
        return block[at(i)];
    }

    public long seq(int i) {
        return seqAt(at(i));
    }

    public double ax(int i) {
        return ax.get(at(i));
    }

    public double ay(int i) {
        return ay.get(at(i));
    }

    public double az(int i) {
        return az.get(at(i));
    }

    public double mx(int i) {
        return mx.get(at(i));
    }

    public double my(int i) {
        return my.get(at(i));
    }

    public double mz(int i) {
        return mz.get(at(i));
    }

    public boolean accelerationPlausible(int i) {
        int k = at(i);
        return Extremum.accelerationPlausible(ax.get(k), ay.get(k), az.get(k));
    }

    /**
     * Extrema appended one by one, then {@link #build()}; written in the columns' own layout, so a builder made
     * with the right capacity builds without a copy.
     */
    public static final class Builder {
        private int size;
        private int capacity;
        private boolean[] max;
        private int[] block;
        private long seqBase;
        private long[] seq;
        private final Channel ax = new Channel(ACC_UNIT);
        private final Channel ay = new Channel(ACC_UNIT);
        private final Channel az = new Channel(ACC_UNIT);
        private final Channel mx = new Channel(MAG_UNIT);
        private final Channel my = new Channel(MAG_UNIT);
        private final Channel mz = new Channel(MAG_UNIT);

        public Builder() {
            this(16);
        }

        public Builder(int capacity) {
            resize(Math.max(0, capacity));
        }

        private Channel[] channels() {
            return new Channel[] {ax, ay, az, mx, my, mz};
        }

        /** The same entries in columns of {@code n} entries. */
        private void resize(int n) {
            int[] b = new int[SLICES * n];
            if (block != null) {
                for (int s = 0; s < SLICES; s++) {
                    System.arraycopy(block, s * capacity, b, s * n, size);
                }
            }
            Channel[] ch = channels();
            for (int c = 0; c < ch.length; c++) {
                ch[c].moveTo(b, (c + 1) * n, size, n);
            }
            block = b;
            max = max == null ? new boolean[n] : Arrays.copyOf(max, n);
            seq = seq == null ? null : Arrays.copyOf(seq, n);
            capacity = n;
        }

        void trim() {
            if (block == null) {
                throw new IllegalStateException("built already");
            }
            // a little room left is kept: the extractor's builder is sized by the session's lines, a few more than its
            // candidates, and the copy of a day's 8 MB block to drop them costs more than it frees
            if (capacity - size > capacity / 8) {
                resize(size);
            }
        }

        public Builder add(Extremum e) {
            return add(e.max(), e.tick(), e.seq(), e.ax(), e.ay(), e.az(), e.mx(), e.my(), e.mz());
        }

        /** The components of an {@link Extremum}, without making one. */
        public Builder add(
                boolean isMax, int t, long s, double vax, double vay, double vaz, double vmx, double vmy, double vmz) {
            int i = begin(isMax, t, s);
            ax.set(i, vax);
            ay.set(i, vay);
            az.set(i, vaz);
            mx.set(i, vmx);
            my.set(i, vmy);
            mz.set(i, vmz);
            size++;
            return this;
        }

        /**
         * An extremum read off one line: its channels in line units, the values {@code c * MS2_PER_MG} and {@code c *
         * UT_PER_UNIT} ({@link ExtremumExtractor}) without {@link #add}'s round trip: a line unit is 8 of the columns'
         * units, a power of two, so {@code 8c * (unit / 8)} is that very double.
         */
        public Builder addLine(boolean isMax, int t, long s, int lax, int lay, int laz, int lmx, int lmy, int lmz) {
            int i = begin(isMax, t, s);
            ax.setUnits(i, ExtremumExtractor.WINDOW * lax);
            ay.setUnits(i, ExtremumExtractor.WINDOW * lay);
            az.setUnits(i, ExtremumExtractor.WINDOW * laz);
            mx.setUnits(i, ExtremumExtractor.WINDOW * lmx);
            my.setUnits(i, ExtremumExtractor.WINDOW * lmy);
            mz.setUnits(i, ExtremumExtractor.WINDOW * lmz);
            size++;
            return this;
        }

        /** Room for entry {@code size}, its kind, tick and lineSeq written; returns its index. */
        private int begin(boolean isMax, int t, long s) {
            if (block == null) {
                throw new IllegalStateException("built already");
            }
            if (size == capacity) {
                resize(Math.max(16, 2 * capacity));
            }
            int i = size;
            max[i] = isMax;
            block[i] = t;
            if (i == 0) {
                seqBase = s;
            }
            if (seq == null && s - seqBase != (int) (s - seqBase)) {
                seq = new long[capacity]; // lineSeq too far from the first for an int: longs from here on
                for (int j = 0; j < i; j++) {
                    seq[j] = seqBase + block[SEQ_SLICE * capacity + j];
                }
            }
            if (seq != null) {
                seq[i] = s;
            } else {
                block[SEQ_SLICE * capacity + i] = (int) (s - seqBase);
            }
            return i;
        }

        public int size() {
            return size;
        }

        /** The columns; the builder cannot be used after. */
        public ExtremumColumns build() {
            return new ExtremumColumns(this);
        }
    }

    /** One channel: whole units of {@code unit} (a slice of the block) while every value is one exactly, else doubles. */
    private static final class Channel {
        private final double unit;
        private int[] units; // from base
        private int base;
        private double[] values; // non-null once a value was not a whole number of units

        Channel(double unit) {
            this.unit = unit;
        }

        double get(int i) {
            if (values == null) { // two methods: each under C1's inlining limit (ExtremumColumns.at says why)
                return inUnits(i);
            }
            return values[i];
        }

        private double inUnits(int i) {
            return units[base + i] * unit;
        }

        /** Into a block of columns of {@code n} entries at {@code at} (the builder copied the slice already). */
        void moveTo(int[] block, int at, int size, int n) {
            if (values != null) {
                values = Arrays.copyOf(values, n);
            } else {
                units = block;
                base = at;
            }
        }

        /** Entry {@code i} as {@code k} whole units. */
        void setUnits(int i, int k) {
            if (values == null) {
                units[base + i] = k;
            } else {
                values[i] = k * unit;
            }
        }

        void set(int i, double v) {
            if (values == null) {
                double k = Math.rint(v / unit);
                // the same bits back (so no -0.0 becomes 0.0), within an int
                if (Math.abs(k) <= Integer.MAX_VALUE
                        && Double.doubleToRawLongBits((int) k * unit) == Double.doubleToRawLongBits(v)) {
                    units[base + i] = (int) k;
                    return;
                }
                int n = units.length / SLICES;
                values = new double[n];
                for (int j = 0; j < i; j++) {
                    values[j] = units[base + j] * unit;
                }
                units = null;
            }
            values[i] = v;
        }
    }
}
