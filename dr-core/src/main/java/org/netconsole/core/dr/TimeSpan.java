package org.netconsole.core.dr;

/** A stretch of a session from {@code fromS} to {@code toS}, seconds since the session started (both included). */
public record TimeSpan(double fromS, double toS) {
    /** No span: NaN ends, so it contains no time. */
    public static final TimeSpan NONE = new TimeSpan(Double.NaN, Double.NaN);

    /** Whether time {@code t} (seconds) lies inside, ends included; never for {@link #NONE}. */
    public boolean contains(double t) {
        return t >= fromS && t <= toS;
    }

    /** False for {@link #NONE} (and any span without a start). */
    public boolean exists() {
        return !Double.isNaN(fromS);
    }
}
