package org.netconsole.link.cli.types;

/** "E,N": a place in local metres east,north of the deployment origin (--start, --points, a control point's place). */
public record EastNorth(double east, double north) {
    public EastNorth {
        if (!Double.isFinite(east) || !Double.isFinite(north)) {
            throw new IllegalArgumentException("E,N must be finite metres, not " + east + "," + north);
        }
    }

    /** Parses "E,N"; the message says what is expected. */
    public static EastNorth parse(String text) {
        double[] v = Numbers.tuple(text, ",", 2);
        if (v == null) {
            throw new IllegalArgumentException(
                    "expected E,N in metres east,north, e.g. 12.5,-3, not '" + text.strip() + "'");
        }
        return new EastNorth(v[0], v[1]);
    }

    @Override
    public String toString() {
        return east + "," + north;
    }

    public static final class Converter extends ParsingConverter<EastNorth> {
        @Override
        protected EastNorth parse(String text) {
            return EastNorth.parse(text);
        }
    }
}
