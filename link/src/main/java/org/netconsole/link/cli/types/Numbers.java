package org.netconsole.link.cli.types;

import java.util.Optional;
import org.netconsole.core.dr.Plausibility;

/**
 * Numbers as options take them: finite always (picocli's own double converter takes NaN and reads
 * 1e309 as Infinity), with the range each kind of knob has.
 */
public final class Numbers {
    private Numbers() {}

    /** A finite decimal number; {@code unit} (may be empty) goes into the message. */
    public static double finite(String text, String unit) {
        double v;
        try {
            v = Double.parseDouble(text.strip());
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("'" + text.strip() + "' is not a number" + of(unit));
        }
        if (!Double.isFinite(v)) {
            throw new IllegalArgumentException("'" + text.strip() + "' is not a finite number" + of(unit));
        }
        return v;
    }

    /** An integer in {@code min..max}, decimal or 0x hexadecimal; {@code what} names the range ("a byte 0..255"). */
    public static int integer(String text, int min, int max, String what) {
        String v = text.strip();
        long n;
        try {
            n = hexOrDecimal(v);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("'" + v + "' is not " + what);
        }
        if (n < min || n > max) {
            throw new IllegalArgumentException(v + " is not " + what);
        }
        return (int) n;
    }

    /** "0x1F" or "31" as a number; NumberFormatException for anything else (callers word their own message). */
    public static long hexOrDecimal(String text) {
        String v = text.strip();
        return v.regionMatches(true, 0, "0x", 0, 2) ? Long.parseLong(v.substring(2), 16) : Long.parseLong(v);
    }

    /**
     * {@code count} finite numbers separated by {@code separator} ("12.5,-3"), or null when the text is
     * not that (the caller's message says what was expected).
     */
    public static double[] tuple(String text, String separator, int count) {
        String[] p = text.strip().split(java.util.regex.Pattern.quote(separator), -1);
        if (p.length != count) {
            return null;
        }
        double[] v = new double[count];
        try {
            for (int i = 0; i < count; i++) {
                v[i] = Double.parseDouble(p[i].strip());
                if (!Double.isFinite(v[i])) {
                    return null;
                }
            }
        } catch (NumberFormatException e) {
            return null;
        }
        return v;
    }

    private static String of(String unit) {
        return unit.isEmpty() ? "" : " of " + unit;
    }

    private static double check(double v, Optional<Plausibility.Finding> f) {
        if (f.isPresent() && f.get().impossible()) {
            throw new IllegalArgumentException(f.get().message());
        }
        return v;
    }

    /** Any finite number (the default for double options, registered by {@code Cli}). */
    public static final class Finite extends ParsingConverter<Double> {
        @Override
        protected Double parse(String text) {
            return finite(text, "");
        }
    }

    /** A finite number that must meet a condition; the message says which. */
    private abstract static class Checked extends ParsingConverter<Double> {
        private final java.util.function.DoublePredicate ok;
        private final String otherwise;

        Checked(java.util.function.DoublePredicate ok, String otherwise) {
            this.ok = ok;
            this.otherwise = otherwise;
        }

        @Override
        protected Double parse(String text) {
            double v = finite(text, "");
            if (!ok.test(v)) {
                throw new IllegalArgumentException(text + " " + otherwise);
            }
            return v;
        }
    }

    /** A finite number above zero: a distance, a duration, a rate, a factor. */
    public static final class Positive extends Checked {
        public Positive() {
            super(v -> v > 0, "is not above 0");
        }
    }

    /** A finite number, zero or more. */
    public static final class NonNegative extends Checked {
        public NonNegative() {
            super(v -> v >= 0, "is negative");
        }
    }

    /** A fraction in 0 (inclusive) to 1 (exclusive). */
    public static final class Fraction extends Checked {
        public Fraction() {
            super(v -> v >= 0 && v < 1, "is not a fraction in 0..1 (1 excluded)");
        }
    }

    /** Degrees in -180..360 (declination, rotation, direction: {@link Plausibility#angle}). */
    public static final class Angle extends ParsingConverter<Double> {
        @Override
        protected Double parse(String text) {
            double v = finite(text, "degrees");
            return check(v, Plausibility.angle(v));
        }
    }

    /** A magnetic inclination in degrees, -90 < I < 90 ({@link Plausibility#inclination}). */
    public static final class Inclination extends ParsingConverter<Double> {
        @Override
        protected Double parse(String text) {
            double v = finite(text, "degrees");
            return check(v, Plausibility.inclination(v));
        }
    }

    /** Weinberg K: refused when impossible ({@link Plausibility#k}); the command warns when unusual. */
    public static final class WeinbergK extends ParsingConverter<Double> {
        @Override
        protected Double parse(String text) {
            double v = finite(text, "");
            return check(v, Plausibility.k(v));
        }
    }
}
