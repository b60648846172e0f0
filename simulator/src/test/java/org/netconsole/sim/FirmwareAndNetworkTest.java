package org.netconsole.sim;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import org.junit.jupiter.api.Test;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.wire.Dialect;
import org.netconsole.sim.output.GroundTruth;
import org.netconsole.sim.site.NetMoteGrid;

class FirmwareAndNetworkTest {

    /** The PC-side rule of ALGORITHM.md section 2 applied to raw lines: 8-sample sums, sign changes. */
    static List<Line.Sample> extremaFromRaw(List<Line.Sample> raw) {
        List<Line.Sample> out = new ArrayList<>();
        int sign = 0;
        long prev = 0;
        for (int k = 7; k < raw.size(); k++) {
            long[] sum = new long[6];
            for (int i = k - 7; i <= k; i++) {
                Line.Sample s = raw.get(i);
                int[] c = {s.ax(), s.ay(), s.az(), s.mx(), s.my(), s.mz()};
                for (int j = 0; j < 6; j++) {
                    sum[j] += c[j];
                }
            }
            if (k >= 8) {
                long d = sum[2] - prev;
                int s = d > 0 ? 1 : d < 0 ? -1 : sign;
                if (sign != 0 && s != sign) {
                    Line.Sample p = mean(raw, k - 1, sign == 1 ? Line.SampleKind.MAX : Line.SampleKind.MIN);
                    out.add(p);
                }
                sign = s;
            }
            prev = sum[2];
        }
        return out;
    }

    static Line.Sample mean(List<Line.Sample> raw, int k, Line.SampleKind kind) {
        long[] sum = new long[6];
        for (int i = k - 7; i <= k; i++) {
            Line.Sample s = raw.get(i);
            int[] c = {s.ax(), s.ay(), s.az(), s.mx(), s.my(), s.mz()};
            for (int j = 0; j < 6; j++) {
                sum[j] += c[j];
            }
        }
        int[] m = new int[6];
        for (int j = 0; j < 6; j++) {
            m[j] = (int) Math.round(sum[j] / 8.0); // half up, as the firmware documents
        }
        return new Line.Sample(kind, k, m[0], m[1], m[2], m[3], m[4], m[5]);
    }

    @Test
    void extremumLinesFollowTheFirmwareRuleOnTheRawSamples() {
        ScenarioSpec spec = ScenarioSpec.straight(30).withStands(2, 2);
        SimulationResult ext = FieldTest.run(spec, 21, LossProfile.CLEAN, Dialect.TINYOS1);
        SimulationResult raw = FieldTest.run(spec.withRawMode(true), 21, LossProfile.CLEAN, Dialect.TINYOS1);
        List<Line.Sample> rawLines = PhysicsTest.lines(raw).values().stream()
                .filter(l -> l instanceof Line.Sample s && s.sampleKind() == Line.SampleKind.RAW)
                .map(l -> (Line.Sample) l)
                .toList();
        for (int i = 0; i < rawLines.size(); i++) {
            assertThat(rawLines.get(i).tick()).isEqualTo(i);
        }
        List<Line.Sample> expected = extremaFromRaw(rawLines);
        List<Line.Sample> actual = PhysicsTest.lines(ext).values().stream()
                .filter(l -> l instanceof Line.Sample s && s.isExtremum())
                .map(l -> (Line.Sample) l)
                .toList();
        assertThat(expected).hasSizeGreaterThan(50);
        assertThat(actual).isEqualTo(expected);
    }

    @Test
    void headerAndCalibrationEventsBracketTheCircle() {
        SimulationResult r = FieldTest.run(ScenarioSpec.straight(20), 2, LossProfile.CLEAN, Dialect.TINYOS2);
        TreeMap<Integer, Line> lines = PhysicsTest.lines(r);
        GroundTruth t = r.truth();
        assertThat(lines.get(0)).isInstanceOf(Line.Header.class);
        Line.Header h = (Line.Header) lines.get(0);
        assertThat(h.navmote()).isEqualTo(0x8001);
        assertThat(h.rateCentiHz()).isEqualTo(3000);
        assertThat(h.startXDm()).isEqualTo((int) Math.round(t.startEast() * 10));
        List<Line.Event> ev = lines.values().stream()
                .filter(l -> l instanceof Line.Event)
                .map(l -> (Line.Event) l)
                .toList();
        assertThat(ev).extracting(Line.Event::code).containsExactly(1, 2);
        assertThat(ev.get(0).tick()).isEqualTo(t.calibration().startTick());
        assertThat(ev.get(1).tick()).isEqualTo(t.calibration().endTick());
        List<GroundTruth.StepTruth> cal =
                t.steps().stream().filter(GroundTruth.StepTruth::calibration).toList();
        assertThat(cal).isNotEmpty();
        assertThat(cal.get(0).tick()).isGreaterThanOrEqualTo(ev.get(0).tick());
        assertThat(cal.get(cal.size() - 1).endTick())
                .isLessThanOrEqualTo(ev.get(1).tick());
        // the circle covers all headings
        Set<Integer> octants = new HashSet<>();
        cal.forEach(s -> octants.add((int) (s.headingDeg() / 45) % 8));
        assertThat(octants).hasSize(8);
    }

    @Test
    void telemetryPositionsAreTheSerialIdGridAndRoutesMatchTheTruth() {
        SimulationResult r = FieldTest.run(ScenarioSpec.track(1), 4, LossProfile.FIELD, Dialect.TINYOS1);
        GroundTruth t = r.truth();
        Map<Integer, GroundTruth.NodeTruth> nodes = new TreeMap<>();
        t.network().netmotes().forEach(n -> nodes.put(n.id(), n));
        List<Message.Telemetry> tel = CaptureDecoding.of(r.relayCapture()).of(Message.Telemetry.class);
        assertThat(tel).isNotEmpty();
        boolean navmoteHeard = false;
        Set<Integer> reporting = new HashSet<>();
        for (Message.Telemetry m : tel) {
            var p = NetMoteGrid.standard().position(m.node());
            assertThat(m.xDm()).isEqualTo((int) Math.round(p.east() * 10));
            assertThat(m.yDm()).isEqualTo((int) Math.round(p.north() * 10));
            assertThat(m.parent()).isEqualTo(nodes.get(m.node()).parent());
            assertThat(m.hops()).isEqualTo(nodes.get(m.node()).hops());
            navmoteHeard |= m.neighbours().stream().anyMatch(n -> n.id() == 0x8001 && n.isNavMote());
            reporting.add(m.node());
        }
        assertThat(navmoteHeard).isTrue();
        assertThat(reporting).isEqualTo(nodes.keySet());
    }

    @Test
    void exfilIsOrderedPerNetMoteAndInterleavedBetweenThem() {
        SimulationResult r = FieldTest.run(ScenarioSpec.track(1), 8, LossProfile.CLEAN, Dialect.TINYOS1);
        List<Message.Exfil> ex = CaptureDecoding.of(r.relayCapture()).of(Message.Exfil.class);
        Map<Integer, Integer> lastSeq = new TreeMap<>();
        int switches = 0;
        int prevOrigin = -1;
        for (Message.Exfil x : ex) {
            Integer last = lastSeq.put(x.origin(), x.lineSeq());
            if (last != null) {
                assertThat(x.lineSeq()).isGreaterThan(last);
            }
            if (prevOrigin >= 0 && prevOrigin != x.origin()) {
                switches++;
            }
            prevOrigin = x.origin();
            int hops = r.truth().network().netmotes().stream()
                    .filter(n -> n.id() == x.origin())
                    .findFirst()
                    .orElseThrow()
                    .hops();
            assertThat(x.hops()).isEqualTo(hops);
        }
        assertThat(lastSeq).hasSizeGreaterThan(2);
        assertThat(switches).isGreaterThan(lastSeq.size());
    }

    @Test
    void listenerHearsTheLinesAsTheNavMoteSentThem() {
        SimulationResult r = FieldTest.run(ScenarioSpec.straight(40), 6, LossProfile.HARSH, Dialect.TINYOS2);
        CaptureDecoding d = CaptureDecoding.of(r.listenerCapture());
        List<Message.NavDump> dumps = d.of(Message.NavDump.class);
        assertThat(dumps).isNotEmpty();
        assertThat(d.of(Message.NavPing.class)).isNotEmpty();
        assertThat(d.of(Message.NavPingReply.class)).isNotEmpty();
        assertThat(d.of(Message.NavDumpAck.class)).isNotEmpty();
        Map<Integer, GroundTruth.LineTruth> truth = new TreeMap<>();
        r.truth().lines().forEach(l -> truth.put(l.lineSeq(), l));
        for (Message.NavDump nd : dumps) {
            GroundTruth.LineTruth lt = truth.get(nd.lineSeq());
            assertThat(String.valueOf(nd.line().kind())).isEqualTo(lt.kind());
            assertThat(nd.line().tick()).isEqualTo(lt.tick());
        }
    }
}
