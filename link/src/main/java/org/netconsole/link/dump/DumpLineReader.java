package org.netconsole.link.dump;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonToken;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.util.HexFormat;
import org.netconsole.core.msg.MessageCodec;
import org.netconsole.core.msg.ReceivedPacket;
import org.netconsole.core.wire.Dialect;
import org.netconsole.core.wire.Frame;
import org.netconsole.core.wire.Packet;
import org.netconsole.core.wire.RawFrame;
import org.netconsole.link.record.RecordingGap;

/**
 * Reads one JSON Lines dump line strictly (docs/DUMP_FORMAT.md): one object, known keys only, each
 * once, integers where integers belong and in range, nothing after the object, and the {@code crc}
 * checked when the line has one. A line is a packet, a frame that is not a packet (raw: its
 * {@code frame} bytes) or a recording gap. A line that is not right is rejected with a short reason,
 * never read as something close to it ({@code "am":52.7} is not AM 52). Not thread-safe: one per reader.
 */
public final class DumpLineReader {
    // Jackson is loaded when a line is parsed, not with this class: a capture is told from a dump
    // without it, and only gap records need databind (decode's start-up time).
    private static final class Json {
        static final JsonFactory FACTORY = new JsonFactory();
    }

    private static final class Gaps {
        static final ObjectMapper MAPPER = new ObjectMapper().enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS);
    }

    private static final HexFormat HEX = HexFormat.of();
    private final byte[] scratch = new byte[DumpFormat.MAX_CRC_INPUT];

    /** What one line held: a packet, a raw frame, a recording gap, or the reason it was rejected. */
    public record Result(ReceivedPacket packet, RawFrame raw, RecordingGap gap, String rejected) {
        static Result reject(String why) {
            return new Result(null, null, null, why);
        }
    }

    private static final int OFFSET = 1;
    private static final int T_US = 1 << 1;
    private static final int DIALECT = 1 << 2;
    private static final int ACK = 1 << 3;
    private static final int AM = 1 << 4;
    private static final int DEST = 1 << 5;
    private static final int SRC = 1 << 6;
    private static final int GROUP = 1 << 7;
    private static final int PAYLOAD = 1 << 8;
    private static final int TYPE = 1 << 9;
    private static final int FIELDS = 1 << 10;
    private static final int ERROR = 1 << 11;
    private static final int CRC = 1 << 12;
    private static final int FRAME = 1 << 13;
    // the keys of a packet line that a raw-frame line does not have
    private static final int PACKET_ONLY = ACK | AM | DEST | SRC | GROUP | PAYLOAD | TYPE | FIELDS;

    /** A reject inside the parse, with the reason as its message; no stack trace is filled in. */
    private static final class Reject extends Exception {
        Reject(String why) {
            super(why, null, false, false);
        }
    }

    /** Reads {@code len} bytes of UTF-8 at {@code off}: one line without its newline. */
    public Result read(byte[] buf, int off, int len) {
        int first = off;
        while (first < off + len && (buf[first] == ' ' || buf[first] == '\t' || buf[first] == '\r')) {
            first++;
        }
        if (first == off + len || !startsJson(buf[first])) {
            return Result.reject("not JSON"); // binary data, at no parser's cost (detect looks at captures too)
        }
        try (JsonParser p = Json.FACTORY.createParser(buf, off, len)) {
            if (p.nextToken() != JsonToken.START_OBJECT) {
                return Result.reject("not an object");
            }
            return object(p, buf, off, len);
        } catch (Reject r) {
            return Result.reject(r.getMessage());
        } catch (IOException e) {
            return Result.reject("not JSON");
        }
    }

    /** The same for a line held as a string (tests, tools). */
    public Result read(String line) {
        byte[] b = line.getBytes(java.nio.charset.StandardCharsets.UTF_8);
        return read(b, 0, b.length);
    }

    private Result object(JsonParser p, byte[] buf, int off, int len) throws IOException, Reject {
        int seen = 0;
        long offset = -1;
        long tUs = 0;
        Dialect dialect = null;
        int token = -1;
        int am = -1;
        int dest = -1;
        int src = Packet.NO_SRC;
        int group = -1;
        byte[] payload = null;
        byte[] frame = null;
        String error = null;
        String crc = null;
        JsonToken t;
        while ((t = p.nextToken()) != JsonToken.END_OBJECT) {
            if (t != JsonToken.FIELD_NAME) {
                throw new Reject("not JSON");
            }
            String name = p.currentName();
            if (seen == 0 && name.equals(RecordingGap.KEY)) {
                return gap(buf, off, len);
            }
            int bit = bit(name);
            if ((seen & bit) != 0) {
                throw new Reject("duplicate key");
            }
            seen |= bit;
            p.nextToken();
            switch (bit) {
                case OFFSET -> offset = integer(p, "offset", 0, Long.MAX_VALUE);
                case T_US -> tUs = integer(p, "t_us", 0, Long.MAX_VALUE);
                case DIALECT -> dialect = p.currentToken() == JsonToken.VALUE_NULL ? null : dialect(p);
                case ACK -> token = (int) integer(p, "ackToken", 0, 0xFF);
                case AM -> am = (int) integer(p, "am", 0, 0xFF);
                case DEST -> dest = (int) integer(p, "dest", 0, 0xFFFF);
                case SRC ->
                    src = p.currentToken() == JsonToken.VALUE_NULL ? Packet.NO_SRC : (int) integer(p, "src", 0, 0xFFFF);
                case GROUP -> group = (int) integer(p, "group", 0, 0xFF);
                case PAYLOAD -> payload = hex(p, "payload");
                case TYPE -> text(p, "type", true);
                case ERROR -> error = text(p, "error", false);
                case FRAME -> {
                    frame = hex(p, "frame");
                    if (frame.length == 0) {
                        throw new Reject("bad frame");
                    }
                }
                case FIELDS -> {
                    if (p.currentToken() != JsonToken.START_OBJECT && p.currentToken() != JsonToken.VALUE_NULL) {
                        throw new Reject("bad fields");
                    }
                    p.skipChildren();
                }
                case CRC -> {
                    crc = p.currentToken() == JsonToken.VALUE_STRING ? p.getText() : null;
                    if (crc == null || crc.length() != 8 || !isHex(crc)) {
                        throw new Reject("bad crc");
                    }
                }
                default -> throw new Reject("unknown key");
            }
        }
        try {
            if (p.nextToken() != null) {
                throw new Reject("trailing data");
            }
        } catch (IOException e) {
            throw new Reject("trailing data");
        }
        if ((seen & FRAME) != 0) {
            return raw(seen, offset, tUs, dialect, frame, error, crc);
        }
        for (int required : new int[] {OFFSET, DIALECT, AM, DEST, GROUP, PAYLOAD}) {
            if ((seen & required) == 0) {
                throw new Reject("missing " + nameOf(required));
            }
        }
        if (dialect == null) {
            throw new Reject("bad dialect");
        }
        if (dialect == Dialect.TINYOS2 && src == Packet.NO_SRC) {
            throw new Reject((seen & SRC) == 0 ? "missing src" : "bad src");
        }
        if (dialect == Dialect.TINYOS1 && src != Packet.NO_SRC) {
            throw new Reject("bad src");
        }
        Packet packet;
        try {
            packet = new Packet(dialect, am, dest, src, group, payload);
        } catch (IllegalArgumentException e) {
            throw new Reject("bad payload");
        }
        Frame.Kind kind = token < 0 ? Frame.Kind.PACKET : Frame.Kind.PACKET_ACK;
        if (crc != null && DumpFormat.crc(kind, token, packet, offset, tUs, scratch) != (int) Long.parseLong(crc, 16)) {
            throw new Reject("crc mismatch");
        }
        return new Result(
                new ReceivedPacket(offset, tUs, kind, token, packet, MessageCodec.decode(packet)), null, null, null);
    }

    /** A raw-frame line: offset, frame, error and the dialect its protocol byte names (null for none). */
    private static Result raw(int seen, long offset, long tUs, Dialect dialect, byte[] frame, String error, String crc)
            throws Reject {
        if ((seen & PACKET_ONLY) != 0) {
            throw new Reject("packet key in a frame line");
        }
        for (int required : new int[] {OFFSET, DIALECT, ERROR}) {
            if ((seen & required) == 0) {
                throw new Reject("missing " + nameOf(required));
            }
        }
        RawFrame f = new RawFrame(offset, tUs, frame, error);
        if (f.dialect() != dialect) {
            throw new Reject("bad dialect");
        }
        if (crc != null && DumpFormat.crc(frame, frame.length, offset, tUs) != (int) Long.parseLong(crc, 16)) {
            throw new Reject("crc mismatch");
        }
        return new Result(null, f, null, null);
    }

    private static boolean startsJson(byte b) {
        return b == '{' || b == '[' || b == '"' || b == '-' || b >= '0' && b <= '9' || b == 't' || b == 'f' || b == 'n';
    }

    private static Result gap(byte[] buf, int off, int len) {
        try {
            JsonNode n = Gaps.MAPPER.readTree(Json.FACTORY.createParser(buf, off, len));
            RecordingGap g = RecordingGap.fromJson(n);
            return g == null ? Result.reject("bad gap record") : new Result(null, null, g, null);
        } catch (IOException e) {
            return Result.reject("not JSON");
        }
    }

    private static int bit(String name) {
        return switch (name) {
            case "offset" -> OFFSET;
            case "t_us" -> T_US;
            case "dialect" -> DIALECT;
            case "ackToken" -> ACK;
            case "am" -> AM;
            case "dest" -> DEST;
            case "src" -> SRC;
            case "group" -> GROUP;
            case "payload" -> PAYLOAD;
            case "type" -> TYPE;
            case "fields" -> FIELDS;
            case "error" -> ERROR;
            case "crc" -> CRC;
            case "frame" -> FRAME;
            default -> 0;
        };
    }

    private static String nameOf(int bit) {
        for (String n : new String[] {"offset", "dialect", "am", "dest", "group", "payload", "error"}) {
            if (bit(n) == bit) {
                return n;
            }
        }
        return "key";
    }

    /** A JSON integer (not 52.7, not "52", not beyond {@code max}) within {@code min..max}. */
    private static long integer(JsonParser p, String name, long min, long max) throws IOException, Reject {
        if (p.currentToken() != JsonToken.VALUE_NUMBER_INT || p.getNumberType() == JsonParser.NumberType.BIG_INTEGER) {
            throw new Reject("bad " + name);
        }
        long v = p.getLongValue();
        if (v < min || v > max) {
            throw new Reject("bad " + name);
        }
        return v;
    }

    private static Dialect dialect(JsonParser p) throws IOException, Reject {
        if (p.currentToken() == JsonToken.VALUE_STRING) {
            String s = p.getText();
            for (Dialect d : Dialect.values()) {
                if (d.id().equals(s)) {
                    return d;
                }
            }
        }
        throw new Reject("bad dialect");
    }

    private static byte[] hex(JsonParser p, String name) throws IOException, Reject {
        if (p.currentToken() != JsonToken.VALUE_STRING) {
            throw new Reject("bad " + name);
        }
        String s = p.getText();
        if (s.length() % 2 != 0 || !isHex(s)) {
            throw new Reject("bad " + name);
        }
        return HEX.parseHex(s);
    }

    private static String text(JsonParser p, String name, boolean nullable) throws IOException, Reject {
        JsonToken t = p.currentToken();
        if (t != JsonToken.VALUE_STRING && !(nullable && t == JsonToken.VALUE_NULL)) {
            throw new Reject("bad " + name);
        }
        return p.getValueAsString();
    }

    private static boolean isHex(String s) {
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            if (!(c >= '0' && c <= '9' || c >= 'a' && c <= 'f')) {
                return false;
            }
        }
        return true;
    }
}
