package org.netconsole.link.cli.types;

/**
 * "T:E,N" (--control-point): the subject certainly was at {@code place} {@code timeS} seconds after the
 * session started. Whether T falls inside the session is checked against the session, once it is read.
 *
 * @param text as typed, the point's label in reports
 */
public record ControlPointArg(double timeS, EastNorth place, String text) {
    public static ControlPointArg parse(String text) {
        String t = text.strip();
        int colon = t.indexOf(':');
        if (colon < 0) {
            throw new IllegalArgumentException(
                    "expected T:E,N (seconds:metres east,north), e.g. 312.5:40,-3, not '" + t + "'");
        }
        String ts = t.substring(0, colon).strip();
        double time;
        try {
            time = Double.parseDouble(ts);
        } catch (NumberFormatException e) {
            time = Double.NaN;
        }
        if (!Double.isFinite(time) || time < 0) {
            throw new IllegalArgumentException(
                    "time must be seconds since the session started (0 or more), not '" + ts + "' in '" + t + "'");
        }
        return new ControlPointArg(time, EastNorth.parse(t.substring(colon + 1)), t);
    }

    public static final class Converter extends ParsingConverter<ControlPointArg> {
        @Override
        protected ControlPointArg parse(String text) {
            return ControlPointArg.parse(text);
        }
    }
}
