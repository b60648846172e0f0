package org.netconsole.sim;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import org.junit.jupiter.api.Test;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.wire.Dialect;
import org.netconsole.sim.firmware.NavLine;
import org.netconsole.sim.firmware.NavMoteFirmware;
import org.netconsole.sim.output.GroundTruth;
import org.netconsole.sim.sensor.RawSamples;

class PropertiesTest {

    @Provide
    Arbitrary<LossProfile> profiles() {
        return Arbitraries.of(LossProfile.CLEAN, LossProfile.FIELD, LossProfile.HARSH);
    }

    /** Whatever the seed, profile and dialect: the capture says exactly what the truth says. */
    @Property(tries = 8)
    void captureAndTruthAgree(@ForAll long seed, @ForAll("profiles") LossProfile profile, @ForAll Dialect dialect) {
        SimulationResult r = FieldTest.run(ScenarioSpec.straight(25).withStands(2, 3), seed, profile, dialect);
        GroundTruth t = r.truth();
        CaptureDecoding d = CaptureDecoding.of(r.relayCapture());
        Map<Integer, Integer> copies = new HashMap<>();
        Set<Integer> corruptSeen = new HashSet<>();
        Map<Integer, GroundTruth.LineTruth> byIndex = new HashMap<>();
        t.lines().forEach(l -> byIndex.put(l.index(), l));
        for (Message.Exfil x : d.of(Message.Exfil.class)) {
            copies.merge(x.lineSeq(), 1, Integer::sum);
            GroundTruth.LineTruth lt = byIndex.get(x.lineSeq());
            if (x.line().tick() != lt.tick() || x.line().kind() != lt.kind().charAt(0)) {
                corruptSeen.add(x.lineSeq());
            }
            assertThat(x.navmote()).isEqualTo(t.navmote());
            assertThat(x.session()).isEqualTo(t.session());
        }
        int reached = 0;
        for (GroundTruth.LineTruth l : t.lines()) {
            assertThat(copies.getOrDefault(l.lineSeq(), 0)).isEqualTo(l.copiesAtRelay());
            assertThat(l.reached()).isEqualTo(l.copiesAtRelay() > 0);
            if (l.lostInEeprom()) {
                assertThat(l.storedBy()).hasSize(1);
            }
            reached += l.reached() ? 1 : 0;
        }
        assertThat(corruptSeen)
                .as("EEPROM corruption only touches channel bytes")
                .isEmpty();
        assertThat(reached).isEqualTo(t.summary().linesReached());
        assertThat(d.of(Message.Malformed.class)).isEmpty();
        if (profile == LossProfile.CLEAN) {
            assertThat(t.summary().linesMissing()).isZero();
            assertThat(d.counters().badFrames()).isZero();
        }
        int packets = (int) d.counters().packets();
        assertThat(packets).isEqualTo(t.summary().relayPackets());
    }

    @Test
    void lineSeqWrapsModulo65536() {
        int n = 70_000;
        int[][] ch = new int[6][n];
        for (int k = 0; k < n; k++) {
            ch[2][k] = 1000 + (k % 16 < 8 ? k % 16 : 16 - k % 16) * 10; // a triangle: one max, one min per 16
        }
        List<NavLine> lines = NavMoteFirmware.run(
                RawSamples.of(ch, 30), new NavMoteFirmware.Session(0x8001, 3000, 0, 0, 0, true), List.of());
        assertThat(lines).hasSize(n + 1);
        NavLine last = lines.get(lines.size() - 1);
        assertThat(last.index()).isEqualTo(n);
        assertThat(last.lineSeq()).isEqualTo(n - 65536);
        assertThat(lines.get(65536).lineSeq()).isZero();
        assertThat(((Line.Sample) lines.get(65536).line()).tick()).isEqualTo(65535);
        List<NavLine> ext = NavMoteFirmware.run(
                RawSamples.of(ch, 30), new NavMoteFirmware.Session(0x8001, 3000, 0, 0, 0, false), List.of());
        // alternating maxima and minima, 2 per 16 samples, at the triangle's corners (MA lags 3.5)
        assertThat(ext.size() - 1).isBetween(2 * (n / 16) - 3, 2 * (n / 16) + 1);
        for (int i = 2; i < ext.size(); i++) {
            assertThat(ext.get(i).line().kind())
                    .isNotEqualTo(ext.get(i - 1).line().kind());
        }
    }
}
