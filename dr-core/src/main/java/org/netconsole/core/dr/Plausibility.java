package org.netconsole.core.dr;

import java.util.Locale;
import java.util.Optional;

/**
 * What the knobs and results of a reconstruction can be (outside: impossible, refused) and what they
 * usually are (outside: implausible, a warning), one set of rules for the CLI's refusals and warnings
 * and the GUI's badge. docs/DEAD_RECKONING.md section 7 lists them with the reasons.
 */
public final class Plausibility {
    /** Largest K accepted: at a waist sensor's swing (fourth root 1.2-1.6) it makes steps of 4-5 m. */
    public static final double K_MAX = 3.0;
    /** K of walkers at the waist: paper Table II has 0.50-0.57; lower-back and slow walkers reach the ends. */
    public static final double K_USUAL_MIN = 0.3;

    public static final double K_USUAL_MAX = 0.8;
    /** Mean step length no walk has (a shuffle is 0.2 m a step, a run 1.5-2 m). */
    public static final double STEP_MIN_M = 0.15;

    public static final double STEP_MAX_M = 2.5;
    /** Mean step length of walking, slow to brisk. */
    public static final double STEP_USUAL_MIN_M = 0.3;

    public static final double STEP_USUAL_MAX_M = 1.2;
    /** Angles (declination, rotation, direction) are taken in -180..180 or 0..360. */
    public static final double ANGLE_MIN_DEG = -180;

    public static final double ANGLE_MAX_DEG = 360;
    /**
     * A map-matching fit that changes K by more than this share, or the rotation by more than
     * {@link #FIT_ROTATION_DEG}, is more likely wrong control points than a wrong calibration:
     * calibrate-k is good to a few per cent and the mounting offset to a few degrees.
     */
    public static final double FIT_K_SHARE = 0.20;

    public static final double FIT_ROTATION_DEG = 30;
    /** A time this far after the session's last line still counts as in it (the operator rounding up). */
    public static final double SESSION_SLACK_S = 1.0;

    private Plausibility() {}

    /** Refused, or only warned about. */
    public enum Severity {
        IMPOSSIBLE,
        IMPLAUSIBLE
    }

    /** One rule's verdict: a sentence for the operator without a leading subject (callers add theirs). */
    public record Finding(Severity severity, String message) {
        public boolean impossible() {
            return severity == Severity.IMPOSSIBLE;
        }
    }

    /** Weinberg K as a knob. */
    public static Optional<Finding> k(double k) {
        if (!Double.isFinite(k) || k <= 0 || k > K_MAX) {
            return impossible(
                    "K %s is not a Weinberg K (0 < K <= %s; walkers have %s-%s)",
                    num(k), num(K_MAX), num(K_USUAL_MIN), num(K_USUAL_MAX));
        }
        if (k < K_USUAL_MIN || k > K_USUAL_MAX) {
            return implausible("K %s is outside the usual %s-%s", num(k), num(K_USUAL_MIN), num(K_USUAL_MAX));
        }
        return Optional.empty();
    }

    /** An angle knob in degrees (declination, rotation, direction). */
    public static Optional<Finding> angle(double deg) {
        if (!Double.isFinite(deg) || deg < ANGLE_MIN_DEG || deg > ANGLE_MAX_DEG) {
            return impossible("%s is not an angle in %s..%s degrees", num(deg), num(ANGLE_MIN_DEG), num(ANGLE_MAX_DEG));
        }
        return Optional.empty();
    }

    /** The site's magnetic inclination (dip below the horizontal, degrees; negative south of the magnetic equator). */
    public static Optional<Finding> inclination(double deg) {
        if (!Double.isFinite(deg) || !(Math.abs(deg) < 90)) {
            return impossible("%s is not a magnetic inclination (-90 < I < 90 degrees)", num(deg));
        }
        return Optional.empty();
    }

    /** The mean step length of a walk: its distance over its steps. */
    public static Optional<Finding> meanStepLength(double metres) {
        if (!Double.isFinite(metres) || metres < STEP_MIN_M || metres > STEP_MAX_M) {
            return impossible(
                    "a mean step of %s m, which no walk has (%s-%s m)", num(metres), num(STEP_MIN_M), num(STEP_MAX_M));
        }
        if (metres < STEP_USUAL_MIN_M || metres > STEP_USUAL_MAX_M) {
            return implausible(
                    "a mean step of %s m, outside the usual %s-%s m",
                    num(metres), num(STEP_USUAL_MIN_M), num(STEP_USUAL_MAX_M));
        }
        return Optional.empty();
    }

    /** A fit that moved K from {@code kBefore} to {@code kAfter} and the rotation by the difference of the two. */
    public static Optional<Finding> fit(
            double kBefore, double kAfter, double rotationBeforeDeg, double rotationAfterDeg) {
        double share = kAfter / kBefore - 1;
        double turn = wrap180(rotationAfterDeg - rotationBeforeDeg);
        boolean k = !(Math.abs(share) <= FIT_K_SHARE);
        boolean rot = !(Math.abs(turn) <= FIT_ROTATION_DEG);
        if (!k && !rot) {
            return Optional.empty();
        }
        String what = (k
                        ? String.format(Locale.ROOT, "K by %+.0f %% (%s to %s)", 100 * share, num(kBefore), num(kAfter))
                        : "")
                + (k && rot ? " and " : "")
                + (rot ? String.format(Locale.ROOT, "the rotation by %+.1f deg", turn) : "");
        return implausible(
                "the fit moves %s, more than %s %% / %s deg: check the control points (times and places)",
                what, num(100 * FIT_K_SHARE), num(FIT_ROTATION_DEG));
    }

    /**
     * A time in a session (a control point's, a calibration span's start) against its span, 0 to
     * {@code sessionEndS} (its last line, {@link #sessionEndS}).
     */
    public static Optional<Finding> timeInSession(double timeS, double sessionEndS) {
        if (!Double.isFinite(timeS) || timeS < 0) {
            return impossible(
                    "t = %s s is before the session started (times are seconds since it started)", num(timeS));
        }
        if (timeS > sessionEndS + SESSION_SLACK_S) {
            return impossible(
                    "t = %s s is after the session ended (its last line is at %s s)",
                    num(timeS), String.format(Locale.ROOT, "%.1f", sessionEndS));
        }
        return Optional.empty();
    }

    /**
     * The session's header rate, where it is one no NavMote samples at (24-60 Hz): a line corrupted with a good CRC,
     * which {@link DeadReckoning#prepare} reads at the usual rate instead (the walk's times then rest on that).
     */
    public static Optional<Finding> headerRate(PreparedSession s) {
        return s.lines()
                .header()
                .filter(h -> !h.plausibleRate())
                .flatMap(h -> implausible(
                        "the header's sample rate %s Hz is not one a NavMote samples at (24-60 Hz), a corrupted"
                                + " line: read at %s Hz",
                        String.format(Locale.ROOT, "%.2f", h.sampleRateHz()), num(s.sampleRateHz())));
    }

    /** When the session ended: its last received line, seconds since it started (the times control points use). */
    public static double sessionEndS(PreparedSession s) {
        int last = 0;
        for (int i = 0; i < s.lines().size(); i++) {
            last = Math.max(last, s.lines().tick(i));
        }
        return last / s.sampleRateHz();
    }

    static double wrap180(double deg) {
        double d = deg % 360;
        if (d > 180) {
            d -= 360;
        } else if (d <= -180) {
            d += 360;
        }
        return d;
    }

    /** Whole numbers as they are, others to four significant digits without trailing zeros: 99999, 0.55, 0.0339. */
    public static String num(double v) {
        if (!Double.isFinite(v)) {
            return Double.toString(v);
        }
        if (v == Math.rint(v) && Math.abs(v) < 1e15) {
            return Long.toString((long) v);
        }
        return new java.math.BigDecimal(v)
                .round(new java.math.MathContext(4))
                .stripTrailingZeros()
                .toPlainString();
    }

    private static Optional<Finding> impossible(String format, Object... args) {
        return Optional.of(new Finding(Severity.IMPOSSIBLE, String.format(Locale.ROOT, format, args)));
    }

    private static Optional<Finding> implausible(String format, Object... args) {
        return Optional.of(new Finding(Severity.IMPLAUSIBLE, String.format(Locale.ROOT, format, args)));
    }
}
