package org.netconsole.core.step;

import java.util.AbstractList;
import java.util.Arrays;
import java.util.List;
import java.util.RandomAccess;

/**
 * An immutable list of extrema held as columns instead of one {@link Extremum} record each: a day's walk has
 * 700,000 candidate extrema, 84 bytes each as records and 37 here. Each channel is kept in line units (an int)
 * whenever that gives back its double bit for bit: an extremum made from lines is a sum of integer line units
 * times a constant ({@link ExtremumExtractor}), so every value of a session round-trips and {@link #get} returns
 * records equal to those that went in. A channel holding any other value (a test's, a NaN) is kept as doubles.
 */
public final class ExtremumColumns extends AbstractList<Extremum> implements RandomAccess {
    /** The least unit of each channel: a raw 8-sample sum's (a single line's value is 8 of them, exactly). */
    private static final double ACC_UNIT = Extremum.MS2_PER_MG / ExtremumExtractor.WINDOW;
    private static final double MAG_UNIT = Extremum.UT_PER_UNIT / ExtremumExtractor.WINDOW;
    private static final ExtremumColumns EMPTY = new Builder(0).build();

    private final int size;
    private final int from; // entry i is the columns' from + i * step
    private final int step;
    private final boolean[] max;
    private final int[] tick;
    private final long[] seq;
    private final Channel ax;
    private final Channel ay;
    private final Channel az;
    private final Channel mx;
    private final Channel my;
    private final Channel mz;

    private ExtremumColumns(Builder b) {
        size = b.size;
        from = 0;
        step = 1;
        max = Arrays.copyOf(b.max, size);
        tick = Arrays.copyOf(b.tick, size);
        seq = Arrays.copyOf(b.seq, size);
        ax = b.ax.trimmed(size);
        ay = b.ay.trimmed(size);
        az = b.az.trimmed(size);
        mx = b.mx.trimmed(size);
        my = b.my.trimmed(size);
        mz = b.mz.trimmed(size);
    }

    private ExtremumColumns(ExtremumColumns c, int from, int step, int size) {
        this.size = size;
        this.from = from;
        this.step = step;
        max = c.max;
        tick = c.tick;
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
        if (maxima instanceof ExtremumColumns a && minima instanceof ExtremumColumns b && a.tick == b.tick
                && a.step == 2 && b.step == 2 && a.from == 0 && b.from == 1 && a.size == b.size
                && a.tick.length == 2 * a.size) {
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
        return new Extremum(max[k], tick[k], seq[k], ax.get(k), ay.get(k), az.get(k), mx.get(k), my.get(k), mz.get(k));
    }

    private int at(int i) {
        if (i < 0 || i >= size) {
            throw new IndexOutOfBoundsException("index " + i + " of " + size);
        }
        return from + i * step;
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
        return tick[at(i)];
    }

    public long seq(int i) {
        return seq[at(i)];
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

    /** Extrema appended one by one, then {@link #build()}. */
    public static final class Builder {
        private int size;
        private boolean[] max;
        private int[] tick;
        private long[] seq;
        private final Channel ax;
        private final Channel ay;
        private final Channel az;
        private final Channel mx;
        private final Channel my;
        private final Channel mz;

        public Builder() {
            this(16);
        }

        public Builder(int capacity) {
            int c = Math.max(1, capacity);
            max = new boolean[c];
            tick = new int[c];
            seq = new long[c];
            ax = new Channel(ACC_UNIT, c);
            ay = new Channel(ACC_UNIT, c);
            az = new Channel(ACC_UNIT, c);
            mx = new Channel(MAG_UNIT, c);
            my = new Channel(MAG_UNIT, c);
            mz = new Channel(MAG_UNIT, c);
        }

        public Builder add(Extremum e) {
            return add(e.max(), e.tick(), e.seq(), e.ax(), e.ay(), e.az(), e.mx(), e.my(), e.mz());
        }

        /** The components of an {@link Extremum}, without making one. */
        public Builder add(boolean isMax, int t, long s, double vax, double vay, double vaz, double vmx, double vmy,
                           double vmz) {
            if (size == tick.length) {
                int n = 2 * size;
                max = Arrays.copyOf(max, n);
                tick = Arrays.copyOf(tick, n);
                seq = Arrays.copyOf(seq, n);
            }
            max[size] = isMax;
            tick[size] = t;
            seq[size] = s;
            ax.set(size, vax);
            ay.set(size, vay);
            az.set(size, vaz);
            mx.set(size, vmx);
            my.set(size, vmy);
            mz.set(size, vmz);
            size++;
            return this;
        }

        public int size() {
            return size;
        }

        public ExtremumColumns build() {
            return new ExtremumColumns(this);
        }
    }

    /** One channel: whole units of {@code unit} while every value is one exactly, else the doubles themselves. */
    private static final class Channel {
        private final double unit;
        private int[] units;
        private double[] values; // non-null once a value was not a whole number of units

        Channel(double unit, int capacity) {
            this.unit = unit;
            this.units = new int[capacity];
        }

        private Channel(double unit, int[] units, double[] values) {
            this.unit = unit;
            this.units = units;
            this.values = values;
        }

        double get(int i) {
            return values != null ? values[i] : units[i] * unit;
        }

        void set(int i, double v) {
            if (values == null) {
                if (i >= units.length) {
                    units = Arrays.copyOf(units, Math.max(2 * units.length, i + 1));
                }
                double k = Math.rint(v / unit);
                // the same bits back (so no -0.0 becomes 0.0), within an int
                if (Math.abs(k) <= Integer.MAX_VALUE && Double.doubleToRawLongBits((int) k * unit)
                        == Double.doubleToRawLongBits(v)) {
                    units[i] = (int) k;
                    return;
                }
                values = new double[units.length];
                for (int j = 0; j < i; j++) {
                    values[j] = units[j] * unit;
                }
                units = null;
            }
            if (i >= values.length) {
                values = Arrays.copyOf(values, Math.max(2 * values.length, i + 1));
            }
            values[i] = v;
        }

        Channel trimmed(int size) {
            return values != null ? new Channel(unit, null, Arrays.copyOf(values, size))
                    : new Channel(unit, Arrays.copyOf(units, size), null);
        }
    }
}
