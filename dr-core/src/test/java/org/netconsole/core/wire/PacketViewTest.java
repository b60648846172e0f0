package org.netconsole.core.wire;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/**
 * The decoder hands a packet frame to {@link FrameListener#onPacket} as a view of its unescaped
 * content where it lies (in the input when nothing was escaped, in the decoder's buffer when
 * something was), the same bytes a record's view writes into scratch, and by default as the Frame
 * record the listener always had.
 */
class PacketViewTest {
    @Test
    void theViewIsTheFrameContentAndTheRecordsOfBothPaths() {
        SplittableRandom rnd = new SplittableRandom(5);
        List<Packet> sent = new ArrayList<>();
        List<byte[]> contents = new ArrayList<>();
        java.io.ByteArrayOutputStream wire = new java.io.ByteArrayOutputStream();
        for (int i = 0; i < 300; i++) {
            byte[] payload = new byte[rnd.nextInt(0, 30)];
            rnd.nextBytes(payload);
            if (i % 3 == 0 && payload.length > 0) {
                payload[0] = 0x7E; // escaped on the wire: the view lies in the decoder's buffer
            }
            Packet p = i % 2 == 0
                    ? Packet.tinyos1(rnd.nextInt(256), rnd.nextInt(65536), rnd.nextInt(256), payload)
                    : Packet.tinyos2(
                            rnd.nextInt(256), rnd.nextInt(65536), rnd.nextInt(65536), rnd.nextInt(256), payload);
            int token = i % 5 == 0 ? rnd.nextInt(256) : -1;
            Dialect d = p.dialect();
            contents.add(FrameEncoder.content(token < 0 ? d.packetNoAckByte() : d.packetAckByte(), token, p));
            wire.writeBytes(token < 0 ? FrameEncoder.encode(p) : FrameEncoder.encodeWithAck(p, token));
            sent.add(p);
        }
        List<byte[]> viewed = new ArrayList<>();
        List<Frame> frames = new ArrayList<>();
        byte[] scratch = new byte[PacketView.MAX_CONTENT];
        new FrameDecoder(new FrameListener() {
                    @Override
                    public void onFrame(Frame frame) {}

                    @Override
                    public void onPacket(PacketView v) {
                        viewed.add(Arrays.copyOfRange(v.bytes(), v.contentStart(), v.payloadEnd()));
                        Frame f = v.frame();
                        frames.add(f);
                        PacketView again = new PacketView()
                                .of(v.offset(), v.timeMicros(), v.kind(), v.token(), f.packet(), scratch);
                        assertThat(Arrays.copyOfRange(scratch, again.contentStart(), again.payloadEnd()))
                                .isEqualTo(viewed.get(viewed.size() - 1));
                        assertThat(again.headerStart()).isEqualTo(v.headerStart() - v.contentStart());
                    }
                })
                .feed(wire.toByteArray());
        List<Frame> byDefault = new ArrayList<>();
        new FrameDecoder(byDefault::add).feed(wire.toByteArray());
        assertThat(viewed).hasSize(sent.size());
        for (int i = 0; i < sent.size(); i++) {
            assertThat(viewed.get(i)).isEqualTo(contents.get(i));
            assertThat(frames.get(i).packet()).isEqualTo(sent.get(i));
        }
        assertThat(frames).isEqualTo(byDefault);
    }
}
