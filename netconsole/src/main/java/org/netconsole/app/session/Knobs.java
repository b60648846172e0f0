package org.netconsole.app.session;

/**
 * The manual map-matching knobs of ALGORITHM.md section 6, as the operator sets them.
 *
 * @param startEast   start point, metres east of the map origin
 * @param startNorth  start point, metres north
 * @param k           Weinberg K (paper eq. 1)
 * @param xOff        static-calibration offset of Hx, microtesla
 * @param yOff        static-calibration offset of Hy, microtesla
 * @param rotationDeg heading rotation (mounting offset), degrees
 * @param declinationDeg magnetic declination, degrees east positive
 * @param loopClosed  the constraint "this walk ended where it started" (issue 7): not a knob of steps 3-6
 *                    but a correction after them (the compass rule of {@code LoopClosure}, which no knob
 *                    can express), kept here so that closing the loop is one undoable edit among the
 *                    knob edits and is saved with them
 */
public record Knobs(
        double startEast,
        double startNorth,
        double k,
        double xOff,
        double yOff,
        double rotationDeg,
        double declinationDeg,
        boolean loopClosed) {

    /** The knobs with the loop open (the walk as dead reckoning gives it). */
    public Knobs(
            double startEast,
            double startNorth,
            double k,
            double xOff,
            double yOff,
            double rotationDeg,
            double declinationDeg) {
        this(startEast, startNorth, k, xOff, yOff, rotationDeg, declinationDeg, false);
    }

    /**
     * One knob: its label, unit, range (what the spinner and the document accept), the slider's span,
     * the step of an arrow key or wheel notch (Shift: ten steps) and the decimals shown.
     *
     * <p>The decimals are what moves the walk by about a centimetre over the 100-150 m a field walk
     * goes from its start: K to 0.0001 (0.02 % of a stride: 2.4 cm over 120 m; at one decimal 0.809 and
     * 0.8075 looked alike and ended 0.07 m apart), positions 0.01 m, compass offsets 0.01 uT (a heading
     * change of up to 0.03 deg at a 21 uT horizontal field: 6 cm at 120 m), angles 0.01 deg (2 cm at 120 m).
     * The step is the finest change an operator makes by hand: 0.1 m, K 0.001, 0.1 uT, 0.1 deg.
     */
    public enum Knob {
        START_E("Start E", "m", -1000, 1000, -1000, 1000, 0.1, 2),
        START_N("Start N", "m", -1000, 1000, -1000, 1000, 0.1, 2),
        /** Any K a walker can have is accepted (Plausibility: 0 < K <= 3); the slider covers the usual ones. */
        K("K", "", 0.01, 3.0, 0.20, 1.00, 0.001, 4),
        X_OFF("Xoff", "µT", -100, 100, -60, 60, 0.1, 2),
        Y_OFF("Yoff", "µT", -100, 100, -60, 60, 0.1, 2),
        ROTATION("Rotation", "°", -180, 180, -180, 180, 0.1, 2),
        DECLINATION("Declination", "°", -90, 90, -45, 45, 0.1, 2);

        public final String label;
        public final String unit;
        public final double min;
        public final double max;
        public final double sliderMin;
        public final double sliderMax;
        public final double step;
        public final int decimals;

        Knob(
                String label,
                String unit,
                double min,
                double max,
                double sliderMin,
                double sliderMax,
                double step,
                int decimals) {
            this.label = label;
            this.unit = unit;
            this.min = min;
            this.max = max;
            this.sliderMin = sliderMin;
            this.sliderMax = sliderMax;
            this.step = step;
            this.decimals = decimals;
        }

        /** The value as the spinner shows it ("0.5438", "40.00"). */
        public String format(double v) {
            return String.format(java.util.Locale.ROOT, "%." + decimals + "f", v);
        }
    }

    public double get(Knob knob) {
        return switch (knob) {
            case START_E -> startEast;
            case START_N -> startNorth;
            case K -> k;
            case X_OFF -> xOff;
            case Y_OFF -> yOff;
            case ROTATION -> rotationDeg;
            case DECLINATION -> declinationDeg;
        };
    }

    /** One knob set; the loop closure stays as it is. */
    public Knobs with(Knob knob, double v) {
        return switch (knob) {
            case START_E -> new Knobs(v, startNorth, k, xOff, yOff, rotationDeg, declinationDeg, loopClosed);
            case START_N -> new Knobs(startEast, v, k, xOff, yOff, rotationDeg, declinationDeg, loopClosed);
            case K -> new Knobs(startEast, startNorth, v, xOff, yOff, rotationDeg, declinationDeg, loopClosed);
            case X_OFF -> new Knobs(startEast, startNorth, k, v, yOff, rotationDeg, declinationDeg, loopClosed);
            case Y_OFF -> new Knobs(startEast, startNorth, k, xOff, v, rotationDeg, declinationDeg, loopClosed);
            case ROTATION -> new Knobs(startEast, startNorth, k, xOff, yOff, v, declinationDeg, loopClosed);
            case DECLINATION -> new Knobs(startEast, startNorth, k, xOff, yOff, rotationDeg, v, loopClosed);
        };
    }

    public Knobs withLoopClosed(boolean closed) {
        return new Knobs(startEast, startNorth, k, xOff, yOff, rotationDeg, declinationDeg, closed);
    }
}
