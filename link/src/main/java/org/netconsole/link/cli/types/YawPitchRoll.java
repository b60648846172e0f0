package org.netconsole.link.cli.types;

/** "YAW,PITCH,ROLL" in degrees (simulate --mounting): yaw -180..360, pitch and roll -90..90. */
public record YawPitchRoll(double yawDeg, double pitchDeg, double rollDeg) {
    public static YawPitchRoll parse(String text) {
        double[] v = Numbers.tuple(text, ",", 3);
        if (v == null || v[0] < -180 || v[0] > 360 || Math.abs(v[1]) > 90 || Math.abs(v[2]) > 90) {
            throw new IllegalArgumentException(
                    "expected YAW,PITCH,ROLL in degrees (yaw -180..360, pitch and roll -90..90),"
                            + " e.g. 5,2,-1, not '" + text.strip() + "'");
        }
        return new YawPitchRoll(v[0], v[1], v[2]);
    }

    public static final class Converter extends ParsingConverter<YawPitchRoll> {
        @Override
        protected YawPitchRoll parse(String text) {
            return YawPitchRoll.parse(text);
        }
    }
}
