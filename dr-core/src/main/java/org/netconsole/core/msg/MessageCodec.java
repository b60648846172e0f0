package org.netconsole.core.msg;

import java.util.ArrayList;
import java.util.List;
import org.netconsole.core.wire.Packet;

/** Payload bytes to typed messages and back. Never throws on bad input: it returns {@link Message.Malformed}. */
public final class MessageCodec {
    private MessageCodec() {
    }

    /** The PROTOCOL.md name of an AM type, or null when the protocol does not define it. */
    public static String typeName(int am) {
        return switch (am) {
            case Message.AM_NAV_PING -> "NAV_PING";
            case Message.AM_NAV_PING_REPLY -> "NAV_PING_REPLY";
            case Message.AM_NAV_DUMP -> "NAV_DUMP";
            case Message.AM_NAV_DUMP_ACK -> "NAV_DUMP_ACK";
            case Message.AM_EXFIL -> "EXFIL";
            case Message.AM_TELEMETRY -> "TELEMETRY";
            case Message.AM_CONTROL -> "CONTROL";
            case Message.AM_CONTROL_ACK -> "CONTROL_ACK";
            default -> null;
        };
    }

    public static Message decode(Packet packet) {
        // No copy: decode reads the array, and Raw and Malformed copy what they keep.
        return packet.readPayload(MessageCodec::decode);
    }

    public static Message decode(int am, byte[] p) {
        try {
            return switch (am) {
                case Message.AM_NAV_PING -> {
                    need(p, 6);
                    yield new Message.NavPing(Bytes.u16(p, 0), Bytes.u8(p, 2), Bytes.u16(p, 3), Bytes.u8(p, 5));
                }
                case Message.AM_NAV_PING_REPLY -> {
                    need(p, 5);
                    yield new Message.NavPingReply(Bytes.u16(p, 0), Bytes.u16(p, 2), Bytes.u8(p, 4));
                }
                case Message.AM_NAV_DUMP -> {
                    need(p, 22);
                    if (p[3] != 0) {
                        throw new MalformedException("reserved byte is not 0");
                    }
                    yield new Message.NavDump(Bytes.u16(p, 0), Bytes.u8(p, 2), Bytes.u16(p, 4), Line.decode(p, 6));
                }
                case Message.AM_NAV_DUMP_ACK -> {
                    need(p, 7);
                    yield new Message.NavDumpAck(Bytes.u16(p, 0), Bytes.u16(p, 2), Bytes.u8(p, 4), Bytes.u16(p, 5));
                }
                case Message.AM_EXFIL -> {
                    need(p, 24);
                    yield new Message.Exfil(Bytes.u16(p, 0), Bytes.u16(p, 2), Bytes.u8(p, 4), Bytes.u8(p, 5),
                            Bytes.u16(p, 6), Line.decode(p, 8));
                }
                case Message.AM_TELEMETRY -> decodeTelemetry(p);
                case Message.AM_CONTROL -> {
                    need(p, 10);
                    yield new Message.Control(Bytes.u16(p, 0), Bytes.u8(p, 2), Bytes.u8(p, 3), Bytes.u16(p, 4),
                            Bytes.i16(p, 6), Bytes.i16(p, 8));
                }
                case Message.AM_CONTROL_ACK -> {
                    need(p, 6);
                    yield new Message.ControlAck(Bytes.u16(p, 0), Bytes.u16(p, 2), Bytes.u8(p, 4), Bytes.u8(p, 5));
                }
                default -> new Message.Raw(am, p);
            };
        } catch (IllegalArgumentException e) { // includes MalformedException
            return new Message.Malformed(am, p, e.getMessage());
        }
    }

    private static Message.Telemetry decodeTelemetry(byte[] p) {
        if (p.length < 18) {
            throw new MalformedException("TELEMETRY needs at least 18 bytes, got " + p.length);
        }
        int n = Bytes.u8(p, 17);
        if (n > Message.Telemetry.MAX_NEIGHBOURS) {
            throw new MalformedException("TELEMETRY lists " + n + " neighbours, at most 3 allowed");
        }
        need(p, 18 + 3 * n);
        List<Message.Neighbour> neighbours = new ArrayList<>(n);
        for (int i = 0; i < n; i++) {
            neighbours.add(new Message.Neighbour(Bytes.u16(p, 18 + 3 * i), Bytes.u8(p, 20 + 3 * i)));
        }
        return new Message.Telemetry(Bytes.u16(p, 0), Bytes.u16(p, 2), Bytes.u8(p, 4), Bytes.u8(p, 5),
                Bytes.u16(p, 6), Bytes.u32(p, 8), Bytes.i16(p, 12), Bytes.i16(p, 14), Bytes.u8(p, 16), neighbours);
    }

    private static void need(byte[] p, int n) {
        if (p.length != n) {
            throw new MalformedException("payload of " + p.length + " bytes, expected " + n);
        }
    }
}
