package org.netconsole.link.cli.types;

/** "PORT|0|off" (gateway --sf1, --sf2): a TCP port, 0 for any free port, or off. */
public record PortOrOff(int port) {
    /** Not served; the same value as {@code GatewayConfig.OFF}. */
    public static final PortOrOff OFF = new PortOrOff(-1);

    public PortOrOff {
        if (port < -1 || port > 65535) {
            throw new IllegalArgumentException("TCP port " + port + " is outside 0..65535");
        }
    }

    public boolean off() {
        return port < 0;
    }

    public static PortOrOff parse(String text) {
        String t = text.strip();
        if (t.equalsIgnoreCase("off")) {
            return OFF;
        }
        try {
            int p = Integer.parseInt(t);
            if (p >= 0 && p <= 65535) {
                return new PortOrOff(p);
            }
        } catch (NumberFormatException e) {
            // the message below says what is expected
        }
        throw new IllegalArgumentException("expected a TCP port 0..65535 or 'off', not '" + t + "'");
    }

    @Override
    public String toString() {
        return off() ? "off" : Integer.toString(port);
    }

    public static final class Converter extends ParsingConverter<PortOrOff> {
        @Override
        protected PortOrOff parse(String text) {
            return PortOrOff.parse(text);
        }
    }
}
