package org.netconsole.app.model;

import java.io.ByteArrayOutputStream;
import java.util.List;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.wire.Dialect;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.core.wire.Packet;

/** Builds RelayMote byte streams with the real frame encoder, for tests. */
public final class TestFrames {
    private final ByteArrayOutputStream out = new ByteArrayOutputStream();

    public static byte[] frame(Message m) {
        return FrameEncoder.encode(Packet.tinyos1(m.am(), 0x007E, Dialect.DEFAULT_GROUP, m.encodePayload()));
    }

    public static byte[] frame2(Message m, int src) {
        return FrameEncoder.encode(Packet.tinyos2(m.am(), 0x007E, src, Dialect.DEFAULT_GROUP, m.encodePayload()));
    }

    public static Message.Telemetry telemetry(
            int node, int parent, int hops, int seq, int flags, List<Message.Neighbour> nbs) {
        return new Message.Telemetry(
                node, parent, hops, 0x0F, seq, seq * 10_000L, node / 100 * 100, node % 100 * 100, flags, nbs);
    }

    public static Message.Exfil exfil(int origin, int navmote, int session, int seq, Line line) {
        return new Message.Exfil(origin, navmote, session, 2, seq & 0xFFFF, line);
    }

    public static Line sample(int tick) {
        return new Line.Sample(
                tick % 2 == 0 ? Line.SampleKind.MAX : Line.SampleKind.MIN,
                tick,
                10,
                20,
                tick % 2 == 0 ? 1300 : 700,
                200,
                0,
                400);
    }

    public TestFrames add(Message m) {
        out.writeBytes(frame(m));
        return this;
    }

    public TestFrames addRaw(byte[] b) {
        out.writeBytes(b);
        return this;
    }

    public byte[] bytes() {
        return out.toByteArray();
    }
}
