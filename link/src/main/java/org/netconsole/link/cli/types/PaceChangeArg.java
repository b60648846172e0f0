package org.netconsole.link.cli.types;

/** "S:PACE" (simulate --pace-change): from {@code atM} metres along the path walk at {@code pace} (1 = normal). */
public record PaceChangeArg(double atM, double pace) {
    public static PaceChangeArg parse(String text) {
        double[] v = Numbers.tuple(text, ":", 2);
        if (v == null || v[0] < 0 || !(v[1] > 0)) {
            throw new IllegalArgumentException(
                    "expected S:PACE (metres along the path, 0 or more : a speed factor above 0,"
                            + " 1 = normal), e.g. 40:1.3, not '" + text.strip() + "'");
        }
        return new PaceChangeArg(v[0], v[1]);
    }

    public static final class Converter extends ParsingConverter<PaceChangeArg> {
        @Override
        protected PaceChangeArg parse(String text) {
            return PaceChangeArg.parse(text);
        }
    }
}
