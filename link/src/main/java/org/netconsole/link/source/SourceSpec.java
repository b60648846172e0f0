package org.netconsole.link.source;

import java.nio.file.Path;
import java.util.Locale;
import java.util.Map;
import org.netconsole.link.sf.SfVersion;

/**
 * A byte source as the operator names it, in the TinyOS MOTECOM style:
 * <ul>
 *   <li>{@code serial@PORT[:BAUD]}: a serial port; BAUD is a number or a TinyOS platform name
 *       ({@code mica2} = 57600, {@code mica2dot} = 19200, ...), 57600 when omitted;</li>
 *   <li>{@code sf@HOST[:PORT]}: a SerialForwarder, 1.x or 2.x (told apart by its handshake); PORT
 *       defaults to 9002 as in TinyOS 2.x; {@code [::1]:9001} for IPv6;</li>
 *   <li>anything else, or {@code file:PATH}: a capture (or JSON Lines dump) to replay.</li>
 * </ul>
 */
public sealed interface SourceSpec {

    /** The RelayMote's MICA2 UART rate (PROTOCOL.md section 1). */
    int DEFAULT_BAUD = 57600;

    /** Baud rates TinyOS tools accept by platform name (net.tinyos.packet.BaudRate, TinyOS 2.x). */
    Map<String, Integer> PLATFORM_BAUD = Map.of(
            "mica",
            19200,
            "mica2",
            57600,
            "mica2dot",
            19200,
            "micaz",
            57600,
            "iris",
            57600,
            "telos",
            115200,
            "telosb",
            115200,
            "tmote",
            115200);

    /** The canonical string, which {@link #parse} reads back to an equal spec. */
    String text();

    record Serial(String port, int baud) implements SourceSpec {
        public Serial {
            if (port == null || port.isBlank()) {
                throw new IllegalArgumentException("serial source needs a port, e.g. serial@/dev/ttyUSB0:57600");
            }
            if (baud <= 0) {
                throw new IllegalArgumentException("baud rate must be positive, not " + baud);
            }
        }

        @Override
        public String text() {
            return "serial@" + port + ":" + baud;
        }
    }

    record Sf(String host, int port) implements SourceSpec {
        public Sf {
            if (host == null || host.isBlank()) {
                throw new IllegalArgumentException("sf source needs a host, e.g. sf@localhost:9002");
            }
            if (port < 1 || port > 65535) {
                throw new IllegalArgumentException("TCP port " + port + " is outside 1..65535");
            }
        }

        @Override
        public String text() {
            return "sf@" + (host.contains(":") ? "[" + host + "]" : host) + ":" + port;
        }
    }

    /** A recorded capture or JSON Lines dump; the replay package opens it. */
    record Replay(Path path) implements SourceSpec {
        @Override
        public String text() {
            return "file:" + path;
        }
    }

    /**
     * Reads a source string.
     *
     * @throws IllegalArgumentException with a one-line message naming what is wrong
     */
    static SourceSpec parse(String text) {
        if (text == null || text.isBlank()) {
            throw new IllegalArgumentException(
                    "empty source (expected serial@PORT[:BAUD], sf@HOST[:PORT] or a capture file)");
        }
        String s = text.strip();
        int at = s.indexOf('@');
        String kind = at > 0 ? s.substring(0, at).toLowerCase(Locale.ROOT) : "";
        if (kind.equals("serial")) {
            return parseSerial(s.substring(at + 1), s);
        }
        if (kind.equals("sf")) {
            return parseSf(s.substring(at + 1), s);
        }
        if (s.regionMatches(true, 0, "file:", 0, 5)) {
            return new Replay(Path.of(s.substring(5)));
        }
        if (at > 0 && kind.matches("[a-z][a-z0-9]*")) {
            throw new IllegalArgumentException("unknown source kind '" + kind + "@' in '" + s
                    + "' (expected serial@PORT[:BAUD], sf@HOST[:PORT] or a capture file)");
        }
        return new Replay(Path.of(s));
    }

    private static Serial parseSerial(String rest, String whole) {
        // The port itself may contain colons (/dev/serial/by-path/...:1.0-port0), so only a
        // trailing number or platform name is taken as the baud.
        int colon = rest.lastIndexOf(':');
        if (colon >= 0) {
            String tail = rest.substring(colon + 1);
            Integer baud = baudOf(tail);
            if (baud != null) {
                return new Serial(rest.substring(0, colon), baud);
            }
            if (tail.isEmpty() || tail.matches("\\d+")) {
                throw new IllegalArgumentException("bad baud rate '" + tail + "' in '" + whole + "'");
            }
        }
        return new Serial(rest, DEFAULT_BAUD);
    }

    private static Integer baudOf(String tail) {
        if (tail.matches("\\d{1,9}")) {
            int b = Integer.parseInt(tail);
            return b > 0 ? b : null;
        }
        return PLATFORM_BAUD.get(tail.toLowerCase(Locale.ROOT));
    }

    private static Sf parseSf(String rest, String whole) {
        String host;
        String port = null;
        if (rest.startsWith("[")) {
            int close = rest.indexOf(']');
            if (close < 0) {
                throw new IllegalArgumentException("unclosed '[' in '" + whole + "'");
            }
            host = rest.substring(1, close);
            String after = rest.substring(close + 1);
            if (!after.isEmpty()) {
                if (!after.startsWith(":")) {
                    throw new IllegalArgumentException("expected ':PORT' after ']' in '" + whole + "'");
                }
                port = after.substring(1);
            }
        } else {
            int colon = rest.lastIndexOf(':');
            if (colon >= 0 && rest.indexOf(':') != colon) {
                throw new IllegalArgumentException("IPv6 host needs brackets: sf@[" + rest + "]:PORT");
            }
            host = colon >= 0 ? rest.substring(0, colon) : rest;
            port = colon >= 0 ? rest.substring(colon + 1) : null;
        }
        if (port == null) {
            return new Sf(host, SfVersion.V2.defaultPort());
        }
        if (!port.matches("\\d{1,5}")) {
            throw new IllegalArgumentException("bad TCP port '" + port + "' in '" + whole + "'");
        }
        return new Sf(host, Integer.parseInt(port));
    }
}
