package org.netconsole.link.dump;

import java.io.ByteArrayOutputStream;
import java.util.List;
import java.util.SplittableRandom;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.wire.Dialect;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.core.wire.Packet;

/**
 * A deterministic capture with every message type, every line kind, both dialects, packets with an
 * ack token, unknown AM types, malformed payloads, negative and large values: the golden input whose
 * `decode` output (test resource every-message.jsonl, written by the Jackson-based code this output
 * path replaced) must stay byte-identical.
 */
final class EveryMessageCapture {
    private EveryMessageCapture() {}

    static byte[] capture() {
        SplittableRandom rnd = new SplittableRandom(2026);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        for (int i = 0; i < 400; i++) {
            Message m = message(rnd, i);
            byte[] payload = m.encodePayload();
            if (i % 37 == 5) {
                payload = java.util.Arrays.copyOf(payload, payload.length - 1); // malformed
            }
            boolean v2 = rnd.nextInt(3) == 0;
            int am = i % 41 == 7 ? 0x99 : m.am(); // an AM type the protocol does not define
            if (payload.length > Dialect.TINYOS1_MAX_PAYLOAD) {
                v2 = true;
            }
            Packet p = v2
                    ? Packet.tinyos2(am, rnd.nextInt(65536), rnd.nextInt(65536), rnd.nextInt(256), payload)
                    : Packet.tinyos1(am, rnd.nextInt(65536), rnd.nextInt(256), payload);
            out.writeBytes(i % 5 == 0 ? FrameEncoder.encodeWithAck(p, rnd.nextInt(256)) : FrameEncoder.encode(p));
            if (i % 11 == 0) {
                out.writeBytes(FrameEncoder.encodeAck(p.dialect(), i & 0xFF));
            }
        }
        return out.toByteArray();
    }

    private static Message message(SplittableRandom rnd, int i) {
        return switch (i % 8) {
            case 0 ->
                new Message.NavPing(0x8000 + rnd.nextInt(256), rnd.nextInt(256), rnd.nextInt(65536), rnd.nextInt(256));
            case 1 -> new Message.NavPingReply(rnd.nextInt(10000), rnd.nextInt(65536), rnd.nextInt(256));
            case 2 -> new Message.NavDump(0x8001, rnd.nextInt(256), rnd.nextInt(65536), line(rnd, i));
            case 3 -> new Message.NavDumpAck(rnd.nextInt(10000), 0x8001, rnd.nextInt(256), rnd.nextInt(65536));
            case 4 ->
                new Message.Exfil(
                        rnd.nextInt(10000),
                        0x8001,
                        rnd.nextInt(256),
                        rnd.nextInt(256),
                        rnd.nextInt(65536),
                        line(rnd, i / 8));
            case 5 -> {
                int n = rnd.nextInt(4);
                List<Message.Neighbour> nb = new java.util.ArrayList<>();
                for (int k = 0; k < n; k++) {
                    nb.add(new Message.Neighbour(
                            rnd.nextBoolean() ? 0x8000 + k : rnd.nextInt(10000), rnd.nextInt(256)));
                }
                yield new Message.Telemetry(
                        rnd.nextInt(10000),
                        rnd.nextBoolean() ? 0xFFFF : rnd.nextInt(10000),
                        rnd.nextInt(256),
                        rnd.nextInt(256),
                        rnd.nextInt(65536),
                        rnd.nextLong(1L << 32),
                        rnd.nextInt(-32768, 32768),
                        rnd.nextInt(-32768, 32768),
                        rnd.nextInt(256),
                        nb);
            }
            case 6 ->
                new Message.Control(
                        rnd.nextInt(65536),
                        rnd.nextInt(1, 5),
                        rnd.nextInt(256),
                        rnd.nextInt(65536),
                        rnd.nextInt(-32768, 32768),
                        rnd.nextInt(-32768, 32768));
            default -> new Message.ControlAck(rnd.nextInt(10000), rnd.nextInt(65536), rnd.nextInt(256), rnd.nextInt(3));
        };
    }

    private static Line line(SplittableRandom rnd, int i) {
        int tick = rnd.nextInt(1 << 24);
        return switch (i % 6) {
            case 0 ->
                new Line.Header(
                        tick,
                        0x8001,
                        rnd.nextInt(1, 65536),
                        rnd.nextInt(-32768, 32768),
                        rnd.nextInt(-32768, 32768),
                        rnd.nextLong(1L << 32));
            case 1 -> new Line.Event(tick, 1 + rnd.nextInt(3));
            default ->
                new Line.Sample(
                        Line.SampleKind.values()[i % 3],
                        tick,
                        rnd.nextInt(-32768, 32768),
                        rnd.nextInt(-32768, 32768),
                        rnd.nextInt(-32768, 32768),
                        rnd.nextInt(-32768, 32768),
                        rnd.nextInt(-32768, 32768),
                        rnd.nextInt(-32768, 32768));
        };
    }
}
