package org.netconsole.link.dump;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.wire.Frame;
import org.netconsole.core.wire.FrameDecoder;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.core.wire.FrameListener;
import org.netconsole.core.wire.Packet;
import org.netconsole.core.wire.PacketView;

/**
 * A worker's buffer copies the header and leading fields a line repeats from the line before
 * ({@link AsciiBuffer.Repeats}): each line must still be the bytes a fresh buffer writes for it, through runs of
 * repeated headers and fields, a value that changes in the middle of a run, a field that repeats after one that
 * changed, other message types and dialects, packets with an ack token, and a value that comes back.
 */
class DumpFormatRepeatsPropertiesTest {

    @Property(tries = 200)
    void aReusedBufferWritesEachLineAsAFreshOne(@ForAll long seed) {
        Random rnd = new Random(seed);
        ByteArrayOutputStream capture = new ByteArrayOutputStream();
        for (int i = rnd.nextInt(1, 120); i > 0; i--) {
            // few values for each field, so that lines repeat their neighbours' in part or whole
            Message m = rnd.nextInt(6) == 0
                    ? new Message.NavPing(0x8000 + rnd.nextInt(2), rnd.nextInt(2), rnd.nextInt(3), 30)
                    : new Message.Exfil(
                            100 + rnd.nextInt(2),
                            0x8001 + rnd.nextInt(2),
                            1 + rnd.nextInt(2),
                            rnd.nextInt(3),
                            rnd.nextInt(3),
                            new Line.Sample(
                                    Line.SampleKind.values()[rnd.nextInt(2)],
                                    rnd.nextInt(3),
                                    rnd.nextInt(-2, 2),
                                    rnd.nextInt(2),
                                    1000,
                                    rnd.nextInt(2) * 32_000,
                                    0,
                                    rnd.nextInt(-1, 1)));
            byte[] payload = m.encodePayload();
            Packet p = rnd.nextInt(4) == 0
                    ? Packet.tinyos2(m.am(), rnd.nextInt(2), 101, 0x7D, payload)
                    : Packet.tinyos1(m.am(), rnd.nextInt(2), 0x7D + rnd.nextInt(2), payload);
            capture.writeBytes(
                    rnd.nextInt(5) == 0 ? FrameEncoder.encodeWithAck(p, rnd.nextInt(2)) : FrameEncoder.encode(p));
        }
        AsciiBuffer reused = new AsciiBuffer(64);
        List<String> got = new ArrayList<>();
        List<String> fresh = new ArrayList<>();
        new FrameDecoder(new FrameListener() {
                    @Override
                    public void onFrame(Frame frame) {}

                    @Override
                    public void onPacket(PacketView v) {
                        int before = reused.size();
                        DumpFormat.LINES.packet(reused, v);
                        got.add(reused.toString().substring(before));
                        AsciiBuffer one = new AsciiBuffer(64);
                        DumpFormat.LINES.packet(one, v);
                        fresh.add(one.toString());
                    }
                })
                .feed(capture.toByteArray());
        assertThat(got).isNotEmpty().isEqualTo(fresh);
    }
}
