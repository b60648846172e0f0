package org.netconsole.link.heard;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.msg.MessageCodec;
import org.netconsole.core.msg.ReceivedPacket;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.core.wire.Frame;
import org.netconsole.core.wire.Packet;

class DumpTrackerTest {
    // capture offsets of the packets this test fed in (JUnit makes a new instance per test)
    private long offset;

    ReceivedPacket rp(int dest, Message m) {
        Packet p = Packet.tinyos1(m.am(), dest, 0x7D, m.encodePayload());
        return new ReceivedPacket(offset++, 0, Frame.Kind.PACKET, -1, p, MessageCodec.decode(p));
    }

    static Line sample(int tick) {
        return new Line.Sample(Line.SampleKind.MIN, tick, 0, 0, 900, 0, 0, 0);
    }

    @Test
    void countsOfferedAckedRetransmittedAndByWhom() {
        DumpTracker t = new DumpTracker();
        t.accept(rp(0xFFFF, new Message.NavPing(0x8002, 7, 40, 85)));
        t.accept(rp(101, new Message.NavDump(0x8002, 7, 0, new Line.Header(0, 0x8002, 3000, 0, 0, 5))));
        t.accept(rp(0x8002, new Message.NavDumpAck(101, 0x8002, 7, 0)));
        t.accept(rp(101, new Message.NavDump(0x8002, 7, 1, sample(8))));
        t.accept(rp(101, new Message.NavDump(0x8002, 7, 1, sample(8)))); // ack missed by the NavMote
        t.accept(rp(102, new Message.NavDump(0x8002, 7, 1, sample(8))));
        t.accept(rp(0x8002, new Message.NavDumpAck(102, 0x8002, 7, 1)));
        t.accept(rp(102, new Message.NavDump(0x8002, 7, 2, sample(16)))); // no ack heard
        t.accept(rp(0, new Message.Telemetry(102, 0, 1, 0x0F, 3, 1000, 100, 200, 1, List.of())));
        SessionStats s = t.sessionStats().get(0);
        assertThat(s.key()).isEqualTo(new SessionKey(0x8002, 7));
        assertThat(s.offered()).isEqualTo(3);
        assertThat(s.transmissions()).isEqualTo(5);
        assertThat(s.retransmitted()).isEqualTo(1);
        assertThat(s.acknowledged()).isEqualTo(2);
        assertThat(s.unacknowledged()).isEqualTo(1);
        assertThat(s.ackedByNetMote()).containsEntry(101, 1L).containsEntry(102, 1L);
        assertThat(s.linesPending()).isEqualTo(40);
        HeardLine l1 = t.lines().get(s.key()).get(1L);
        assertThat(l1.destinations()).containsExactly(101, 101, 102);
        assertThat(l1.tick()).isEqualTo(8);
        NetMoteActivity n102 =
                t.netmotes().stream().filter(n -> n.id() == 102).findFirst().orElseThrow();
        assertThat(n102.rfPower()).isEqualTo(0x0F);
        assertThat(n102.linesStored()).isEqualTo(1);
        assertThat(n102.lastActivity()).contains("receiving dump");
        assertThat(t.packetsByType()).containsEntry("NAV_DUMP", 5L).containsEntry("TELEMETRY", 1L);
    }

    @Test
    void unwrapsLineSeqInStreamOrderAcrossTheWrap() {
        DumpTracker t = new DumpTracker();
        for (int seq = 65530; seq < 65546; seq++) {
            int s16 = seq & 0xFFFF;
            t.accept(rp(101, new Message.NavDump(0x8001, 1, s16, sample(seq))));
            t.accept(rp(0x8001, new Message.NavDumpAck(101, 0x8001, 1, s16)));
            if (seq == 65540) {
                // a late retransmission from before the wrap
                t.accept(rp(101, new Message.NavDump(0x8001, 1, 65535, sample(65535))));
            }
        }
        var lines = t.lines().values().iterator().next();
        assertThat(lines.firstKey()).isEqualTo(65530L);
        assertThat(lines.lastKey()).isEqualTo(65545L);
        assertThat(lines).hasSize(16);
        assertThat(lines.get(65535L).transmissions()).isEqualTo(2);
    }

    @Test
    void aLongSilenceOfTheListenerIsBridgedByTheTicks() {
        // raw mode (one line per sample): the listener hears 0..99, then nothing until line 69,900, then 110,000
        DumpTracker t = new DumpTracker();
        long[][] heard = {{0, 99}, {69_900, 69_950}, {110_000, 110_010}};
        for (long[] run : heard) {
            for (long seq = run[0]; seq <= run[1]; seq++) {
                Line l = new Line.Sample(Line.SampleKind.RAW, (int) seq + 5, 0, 0, 1000, 0, 0, 0);
                t.accept(rp(101, new Message.NavDump(0x8001, 1, (int) (seq & 0xFFFF), l)));
                t.accept(rp(0x8001, new Message.NavDumpAck(101, 0x8001, 1, (int) (seq & 0xFFFF))));
            }
        }
        var lines = t.lines().values().iterator().next();
        assertThat(lines.keySet())
                .contains(0L, 99L, 69_900L, 69_950L, 110_000L, 110_010L)
                .hasSize(100 + 51 + 11);
        assertThat(lines.get(110_005L).ackedBy()).containsKey(101);
    }

    @Test
    void unknownAndMalformedPacketsAreCounted() {
        DumpTracker t = new DumpTracker();
        Packet raw = Packet.tinyos1(0x10, 1, 0x7D, new byte[] {1, 2});
        t.accept(new ReceivedPacket(0, 0, Frame.Kind.PACKET, -1, raw, MessageCodec.decode(raw)));
        Packet bad = Packet.tinyos1(Message.AM_NAV_DUMP, 1, 0x7D, new byte[] {1, 2, 3});
        t.accept(new ReceivedPacket(1, 0, Frame.Kind.PACKET, -1, bad, MessageCodec.decode(bad)));
        assertThat(t.packetsByType()).containsEntry("AM 0x10", 1L).containsEntry("malformed", 1L);
        assertThat(t.sessionStats()).isEmpty();
    }
}
