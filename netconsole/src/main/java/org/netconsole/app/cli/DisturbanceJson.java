package org.netconsole.app.cli;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.Locale;
import org.netconsole.core.disturbance.DisturbanceReport;
import org.netconsole.core.heading.CompassCalibration;

/** The magnetic disturbances of a session for summary.json and process's one line (docs/DEAD_RECKONING.md). */
final class DisturbanceJson {
    private DisturbanceJson() {}

    /** {@code magnetic_disturbances}: the reference, the thresholds and the disturbed spans (steps 1-based, as the CSV). */
    static void put(ObjectNode session, DisturbanceReport r, boolean bridging) {
        ObjectNode m = session.putObject("magnetic_disturbances");
        m.put("judged_steps", r.judged());
        if (r.judged() > 0) {
            m.put("reference_field_ut", round(r.referenceFieldUt(), 2));
            m.put("reference_dip_deg", round(r.referenceDipDeg(), 2));
            m.put("field_noise_ut", round(r.fieldNoiseUt(), 3));
            m.put("dip_noise_deg", round(r.dipNoiseDeg(), 3));
            m.put("field_threshold_ut", round(r.fieldThresholdUt(), 3));
            m.put("dip_threshold_deg", round(r.dipThresholdDeg(), 3));
        }
        m.put("bridging", bridging);
        m.put("disturbed_steps", r.disturbedSteps());
        m.put("bridged_steps", r.bridgedSteps());
        ArrayNode spans = m.putArray("spans");
        for (DisturbanceReport.Span s : r.spans()) {
            ObjectNode o = spans.addObject();
            o.put("from_s", round(s.fromS(), 3));
            o.put("to_s", round(s.toS(), 3));
            o.put("first_step", s.firstStep() + 1);
            o.put("last_step", s.lastStep() + 1);
            o.put("steps", s.steps());
            o.put("worst_field_ut", round(s.worstFieldUt(), 2));
            o.put("worst_dip_deg", round(s.worstDipDeg(), 2));
            o.put("bridged", s.bridged());
            o.put("bridged_steps", s.bridgedSteps());
            o.put("bridge", s.bridge().name().toLowerCase(Locale.ROOT));
            if (!Double.isNaN(s.turnDeg())) {
                o.put("accelerometer_turn_deg", round(s.turnDeg(), 1));
            }
        }
    }

    /** {@link #line(DisturbanceReport)}, or why nothing was judged: no compass calibration (its field turns with heading). */
    static String line(DisturbanceReport r, CompassCalibration c) {
        return c.equals(CompassCalibration.NONE) ? "  magnetic field: not judged (compass uncalibrated)" : line(r);
    }

    /** process's line for a session: how much of the walk was disturbed and the worst of it. */
    static String line(DisturbanceReport r) {
        if (r.judged() == 0) {
            return "  magnetic field: too few steps to judge";
        }
        if (r.spans().isEmpty()) {
            return String.format(
                    Locale.ROOT,
                    "  magnetic field: no disturbance (%.1f uT, dip %.1f deg, %d steps judged)",
                    r.referenceFieldUt(),
                    r.referenceDipDeg(),
                    r.judged());
        }
        DisturbanceReport.Span worst = r.spans().get(0);
        for (DisturbanceReport.Span s : r.spans()) {
            if (Math.abs(s.worstFieldUt()) / r.fieldThresholdUt() + Math.abs(s.worstDipDeg()) / r.dipThresholdDeg()
                    > Math.abs(worst.worstFieldUt()) / r.fieldThresholdUt()
                            + Math.abs(worst.worstDipDeg()) / r.dipThresholdDeg()) {
                worst = s;
            }
        }
        int n = r.spans().size();
        return String.format(
                Locale.ROOT,
                "  magnetic disturbances: %d span%s, %d steps (%d bridged); worst %+.1f uT, dip %+.1f"
                        + " deg at %.1f-%.1f s (reference %.1f uT, dip %.1f deg)",
                n,
                n == 1 ? "" : "s",
                r.disturbedSteps(),
                r.bridgedSteps(),
                worst.worstFieldUt(),
                worst.worstDipDeg(),
                worst.fromS(),
                worst.toS(),
                r.referenceFieldUt(),
                r.referenceDipDeg());
    }

    private static double round(double v, int decimals) {
        double k = Math.pow(10, decimals);
        return Math.round(v * k) / k;
    }
}
