package org.netconsole.app.model;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.reassembly.SessionKey;

class LiveModelTest {
    private static final int NAV = 0x8001;

    private static void feed(LiveModel m, byte[] b, long t) {
        m.onBytes(b, 0, b.length, t);
    }

    /**
     * The window sees only the newest snapshot: after a reset the generation may already have passed the last one it
     * saw, so a fresh start (another capture of the same NavMote session) is told by the epoch, not by the generation.
     */
    @Test
    void aResetStartsANewEpochWhateverTheGenerationReached() {
        LiveModel m = new LiveModel();
        ModelSnapshot before = null;
        for (int i = 0; i < 3; i++) {
            before = m.snapshot();
        }
        m.reset();
        ModelSnapshot after = null;
        for (int i = 0; i < 5; i++) {
            after = m.snapshot();
        }
        assertThat(after.generation()).isGreaterThan(before.generation());
        assertThat(after.epoch()).isNotEqualTo(before.epoch());
        assertThat(m.snapshot().epoch()).isEqualTo(after.epoch());
    }

    @Test
    void telemetryBuildsTheNetworkWithParentsHopsAndNavMotes() {
        LiveModel m = new LiveModel();
        feed(
                m,
                TestFrames.frame(TestFrames.telemetry(
                        101, 0, 1, 1, 0, List.of(new Message.Neighbour(201, 230), new Message.Neighbour(NAV, 120)))),
                1_000_000);
        feed(m, TestFrames.frame(TestFrames.telemetry(201, 101, 2, 1, 0, List.of())), 1_500_000);
        ModelSnapshot s = m.snapshot();
        NodeInfo n101 = s.network().node(101);
        assertThat(n101.parent()).isZero();
        assertThat(n101.hops()).isEqualTo(1);
        assertThat(n101.gridCol()).isEqualTo(1);
        assertThat(n101.gridRow()).isEqualTo(1);
        assertThat(s.network().node(201).parent()).isEqualTo(101);
        // the RelayMote is known as 101's parent before it says anything itself
        assertThat(s.network().node(0)).isNotNull();
        assertThat(s.network().node(0).hasTelemetry()).isFalse();
        assertThat(s.network().navMotes()).singleElement().satisfies(nav -> {
            assertThat(nav.id()).isEqualTo(NAV);
            assertThat(nav.heardBy()).extracting(NavMoteInfo.Sighting::netmote).containsExactly(101);
            assertThat(nav.heardBy().get(0).quality()).isEqualTo(120);
        });
        assertThat(s.packets()).hasSize(2);
        assertThat(s.packets().get(0).typeName()).isEqualTo("TELEMETRY");
        assertThat(s.packets().get(0).node()).isEqualTo(101);
        assertThat(s.packets().get(0).summary()).contains("node 101", "parent 0", "1 hop,", "0x8001 q120");
    }

    @Test
    void aNodeGoesStaleAfterThreeOfItsTelemetryIntervalsOfSilence() {
        LiveModel m = new LiveModel();
        for (int i = 0; i < 4; i++) {
            feed(m, TestFrames.frame(TestFrames.telemetry(101, 0, 1, i, 0, List.of())), i * 10_000_000L);
            feed(m, TestFrames.frame(TestFrames.telemetry(102, 0, 1, i, 0, List.of())), i * 10_000_000L + 1);
        }
        assertThat(m.snapshot().network().node(101).stale()).isFalse();
        assertThat(m.snapshot().network().node(101).intervalMicros()).isEqualTo(10_000_000L);
        // 102 keeps reporting, 101 falls silent: after 3 intervals (30 s) it is stale
        for (int i = 4; i < 8; i++) {
            feed(m, TestFrames.frame(TestFrames.telemetry(102, 0, 1, i, 0, List.of())), i * 10_000_000L);
        }
        ModelSnapshot s = m.snapshot();
        assertThat(s.network().node(101).stale()).isTrue();
        assertThat(s.network().node(102).stale()).isFalse();
    }

    @Test
    void sessionsCountReceivedExpectedMissingAndDuplicates() {
        LiveModel m = new LiveModel();
        TestFrames f = new TestFrames();
        f.add(TestFrames.exfil(101, NAV, 1, 0, new Line.Header(0, NAV, 3000, 0, 0, 0)));
        for (int seq = 1; seq <= 20; seq++) {
            if (seq >= 5 && seq <= 7 || seq == 12) {
                continue; // lost
            }
            f.add(TestFrames.exfil(101, NAV, 1, seq, TestFrames.sample(seq * 10)));
        }
        f.add(TestFrames.exfil(201, NAV, 1, 3, TestFrames.sample(30))); // same line via another NetMote
        f.add(TestFrames.exfil(201, NAV, 1, 4, TestFrames.sample(41))); // differing copy
        feed(m, f.bytes(), 5_000_000);
        SessionSummary s = m.snapshot().session(new SessionKey(NAV, 1));
        assertThat(s.header()).isNotNull();
        assertThat(s.header().sampleRateHz()).isEqualTo(30.0);
        assertThat(s.expected()).isEqualTo(21);
        assertThat(s.received()).isEqualTo(17);
        assertThat(s.missing()).extracting(Object::toString).containsExactly("5-7", "12");
        assertThat(s.duplicates()).isEqualTo(2);
        assertThat(s.conflicts()).isEqualTo(1);
        assertThat(m.lines(new SessionKey(NAV, 1))).hasSize(17).first().isInstanceOf(Line.Header.class);
        assertThat(m.snapshot().linesReceived()).isEqualTo(17);
    }

    @Test
    void lineSeqIsUnwrappedPast65535ByTickOrder() {
        LiveModel m = new LiveModel();
        TestFrames f = new TestFrames();
        for (int seq = 65530; seq < 65546; seq++) {
            f.add(TestFrames.exfil(101, NAV, 2, seq, TestFrames.sample(seq * 4)));
        }
        feed(m, f.bytes(), 1);
        SessionSummary s = m.snapshot().session(new SessionKey(NAV, 2));
        assertThat(s.expected()).isEqualTo(65546);
        assertThat(s.received()).isEqualTo(16);
        assertThat(s.missing()).extracting(Object::toString).containsExactly("0-65529");
    }

    @Test
    void crcErrorsAreCountedAndTheDecoderStaysInSync() {
        LiveModel m = new LiveModel();
        byte[] good = TestFrames.frame(TestFrames.telemetry(101, 0, 1, 1, 0, List.of()));
        byte[] bad = good.clone();
        bad[5] ^= 0x01;
        feed(m, new TestFrames().addRaw(bad).addRaw(good).bytes(), 1);
        ModelSnapshot s = m.snapshot();
        assertThat(s.counters().crcErrors()).isEqualTo(1);
        assertThat(s.packets()).hasSize(1);
    }

    @Test
    void choosingOneDialectCountsTheOtherAsForeign() {
        LiveModel m = new LiveModel();
        m.setDialect(DialectChoice.TINYOS1);
        Message t = TestFrames.telemetry(101, 0, 1, 1, 0, List.of());
        feed(
                m,
                new TestFrames()
                        .addRaw(TestFrames.frame(t))
                        .addRaw(TestFrames.frame2(t, 101))
                        .bytes(),
                1);
        assertThat(m.snapshot().packets()).hasSize(1);
        assertThat(m.snapshot().foreignDialect()).isEqualTo(1);
    }

    @Test
    void snapshotsAreImmutableWhileTheModelGoesOn() {
        LiveModel m = new LiveModel();
        feed(m, TestFrames.frame(TestFrames.telemetry(101, 0, 1, 1, 0, List.of())), 1);
        ModelSnapshot first = m.snapshot();
        for (int i = 0; i < 5000; i++) { // crosses a log chunk boundary
            feed(m, TestFrames.frame(TestFrames.telemetry(101, 0, 1, i, 0, List.of())), i + 2);
        }
        assertThat(first.packets()).hasSize(1);
        assertThat(m.snapshot().packets()).hasSize(5001);
        assertThat(m.snapshot().packets().get(4500).index()).isEqualTo(4500);
        assertThat(m.dirty()).isFalse();
        m.reset();
        assertThat(m.snapshot().packets()).isEmpty();
        assertThat(first.packets()).hasSize(1);
    }

    @Test
    void ratesAreOverTheLastFiveSecondsOfDataTime() {
        LiveModel m = new LiveModel();
        byte[] b = TestFrames.frame(TestFrames.telemetry(101, 0, 1, 1, 0, List.of()));
        for (int i = 0; i < 100; i++) {
            feed(m, b, 10_000_000L + i * 100_000L); // 10 packets/s for 10 s
        }
        ModelSnapshot s = m.snapshot();
        assertThat(s.packetsPerSecond()).isBetween(9.5, 10.5);
        assertThat(s.bytesPerSecond()).isBetween(9.5 * b.length, 10.5 * b.length);
    }
}
