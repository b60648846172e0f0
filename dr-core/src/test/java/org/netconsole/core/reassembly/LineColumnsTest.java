package org.netconsole.core.reassembly;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.netconsole.core.msg.Line;

/** A session's lines held as bytes read back as the lines that went in. */
class LineColumnsTest {
    @Test
    void linesComeBackEqual() {
        List<Line> in = new ArrayList<>();
        in.add(new Line.Header(0, 0x8001, 3000, -120, 450, 123456789L));
        for (int i = 1; i < 300; i++) {
            in.add(
                    i % 50 == 0
                            ? new Line.Event(i * 7, 1 + i % 2)
                            : new Line.Sample(
                                    i % 3 == 0
                                            ? Line.SampleKind.RAW
                                            : i % 2 == 0 ? Line.SampleKind.MAX : Line.SampleKind.MIN,
                                    i * 7,
                                    -i,
                                    i,
                                    1000 - i,
                                    32767,
                                    -32768,
                                    i * 100));
        }
        long[] seq = new long[in.size()];
        for (int i = 0; i < seq.length; i++) {
            seq[i] = i;
        }
        SessionLines s = new SessionLines(
                new SessionKey(0x8001, 1),
                in,
                seq,
                new ReassemblyReport(
                        new SessionKey(0x8001, 1), in.size(), in.size(), in.size(), 0, List.of(), 0, List.of()));
        assertThat(s.lines()).isInstanceOf(LineColumns.class).containsExactlyElementsOf(in);
        for (int i = 0; i < in.size(); i++) {
            assertThat(((LineColumns) s.lines()).tick(i)).isEqualTo(in.get(i).tick());
        }
        assertThat(LineColumns.copyOf(s.lines())).isSameAs(s.lines());
    }

    /** Lines of every kind, channels at both ends of their range and az beyond what the sensor reports. */
    private static List<Line> everyKind(long seed) {
        java.util.SplittableRandom rnd = new java.util.SplittableRandom(seed);
        List<Line> in = new ArrayList<>();
        in.add(new Line.Header(0, 0x8001, 3000, -120, 450, 4_000_000_000L));
        for (int i = 1; i < 2000; i++) {
            int tick = rnd.nextInt(0, Line.MAX_TICK + 1);
            int r = rnd.nextInt(10);
            if (r == 0) {
                in.add(new Line.Event(tick, 1 + rnd.nextInt(3)));
            } else {
                int[] v = new int[6];
                for (int c = 0; c < 6; c++) {
                    v[c] = rnd.nextInt(4) == 0
                            ? (rnd.nextBoolean() ? Short.MIN_VALUE : Short.MAX_VALUE)
                            : rnd.nextInt(-3000, 3000);
                }
                Line.SampleKind kind = Line.SampleKind.values()[r % 3];
                in.add(new Line.Sample(kind, tick, v[0], v[1], v[2], v[3], v[4], v[5]));
            }
        }
        return in;
    }

    private static SessionLines session(List<Line> in) {
        long[] seq = new long[in.size()];
        for (int i = 0; i < seq.length; i++) {
            seq[i] = i;
        }
        return new SessionLines(new SessionKey(0x8001, 1), in, seq, null);
    }

    @Test
    void aLinesTickIsItsBytesOneToThreeLittleEndianForEveryValue() {
        java.util.SplittableRandom rnd = new java.util.SplittableRandom(13);
        for (int i = 0; i < 100_000; i++) {
            long lo = i < 4 ? new long[] {0, -1, Long.MIN_VALUE, Long.MAX_VALUE}[i] : rnd.nextLong();
            long bytes = (lo >>> 48 & 0xFF) | (lo >>> 40 & 0xFF) << 8 | (lo >>> 32 & 0xFF) << 16; // the layout's own
            assertThat(LineColumns.tickOf(lo)).as(Long.toHexString(lo)).isEqualTo((int) bytes);
        }
    }

    @Test
    void accessorsReadWhatTheRecordsHold() {
        List<Line> in = everyKind(3);
        SessionLines s = session(in);
        int unreadable = 0;
        for (int i = 0; i < in.size(); i++) {
            Line l = in.get(i);
            assertThat(s.tick(i)).isEqualTo(l.tick());
            assertThat(s.kind(i)).isEqualTo(l.kind());
            assertThat(s.isSample(i)).isEqualTo(l instanceof Line.Sample);
            if (l instanceof Line.Sample x) {
                assertThat(new int[] {
                            s.channel(i, 0),
                            s.channel(i, 1),
                            s.channel(i, 2),
                            s.channel(i, 3),
                            s.channel(i, 4),
                            s.channel(i, 5)
                        })
                        .containsExactly(x.ax(), x.ay(), x.az(), x.mx(), x.my(), x.mz());
                assertThat(s.readableSample(i)).isEqualTo(x.readable());
                unreadable += x.readable() ? 0 : 1;
            } else {
                assertThat(s.readableSample(i)).isFalse();
            }
            if (l instanceof Line.Event e) {
                assertThat(s.eventCode(i)).isEqualTo(e.code());
            }
        }
        assertThat(unreadable).isPositive(); // both answers of readableSample were asked
    }

    @Test
    void encodeIntoWritesTheLinesBytes() {
        byte[] into = new byte[Line.SIZE];
        for (Line l : everyKind(5)) {
            java.util.Arrays.fill(into, (byte) 0x5A); // what the last line left must not show through
            l.encodeInto(into);
            assertThat(into).as("%s", l).containsExactly(l.encode());
        }
    }

    @Test
    void implausibleLinesLeaveTheOthersAsTheyWere() {
        List<Line> in = everyKind(7);
        SessionLines s = new SessionLines(
                new SessionKey(0x8001, 1),
                in,
                session(in).seq(),
                new ReassemblyReport(
                        new SessionKey(0x8001, 1), in.size(), in.size(), in.size(), 0, List.of(), 0, List.of()));
        SessionLines seen = s.implausibleAsLost();
        List<Line> kept = new ArrayList<>();
        for (Line l : in) {
            if (!(l instanceof Line.Sample x && !x.readable())) {
                kept.add(l);
            }
        }
        assertThat(kept).hasSizeLessThan(in.size());
        assertThat(seen.lines()).isInstanceOf(LineColumns.class).containsExactlyElementsOf(kept);
    }
}
