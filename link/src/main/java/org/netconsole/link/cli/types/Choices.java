package org.netconsole.link.cli.types;

import java.util.Locale;
import org.netconsole.core.heading.CompassCalibrator;
import org.netconsole.core.wire.Dialect;

/** Converters for the enums options name in lower case (the message lists the choices). */
public final class Choices {
    private Choices() {}

    /** "tinyos1|tinyos2" (--dialect). */
    public static final class DialectConverter extends ParsingConverter<Dialect> {
        @Override
        protected Dialect parse(String text) {
            return Dialect.fromId(text);
        }
    }

    /** "circle|percentile|ellipse" (--calibration-method, calibrate-compass --method). */
    public static final class MethodConverter extends ParsingConverter<CompassCalibrator.Method> {
        @Override
        protected CompassCalibrator.Method parse(String text) {
            return switch (text.toLowerCase(Locale.ROOT)) {
                case "circle" -> CompassCalibrator.Method.CIRCLE;
                case "percentile" -> CompassCalibrator.Method.PERCENTILE;
                case "ellipse" -> CompassCalibrator.Method.ELLIPSE;
                default ->
                    throw new IllegalArgumentException(
                            "unknown method '" + text + "' (expected circle, percentile or ellipse)");
            };
        }
    }

    /** An address to listen on (--bind), looked up when parsed. */
    public static final class AddressConverter extends ParsingConverter<java.net.InetAddress> {
        @Override
        protected java.net.InetAddress parse(String text) {
            try {
                return java.net.InetAddress.getByName(text);
            } catch (java.net.UnknownHostException e) {
                throw new IllegalArgumentException("unknown address '" + text + "'");
            }
        }
    }
}
