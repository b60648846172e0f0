package org.netconsole.listener.compare;

import static org.assertj.core.api.Assertions.assertThat;
import static org.netconsole.listener.ListenerCli.cli;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.TreeSet;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.reassembly.SeqRange;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.core.wire.Packet;
import org.netconsole.link.compare.Compare;
import org.netconsole.link.compare.CompareReport;
import org.netconsole.link.compare.SessionComparison;
import org.netconsole.listener.ListenerCli.Run;
import org.netconsole.listener.field.ProtocolField;

class CompareTest {
    private static final int NAV = 0x8001;
    private static final int SESSION = 2;

    @TempDir
    Path dir;

    // ---- hand-built captures -------------------------------------------------------------------

    /** Frames on the air or the UART, built with FrameEncoder. */
    static final class Air {
        final ByteArrayOutputStream out = new ByteArrayOutputStream();

        Air dump(int netmote, int seq16, Line line) {
            return put(Message.AM_NAV_DUMP, netmote, new Message.NavDump(NAV, SESSION, seq16, line));
        }

        Air ack(int netmote, int seq16) {
            return put(Message.AM_NAV_DUMP_ACK, NAV, new Message.NavDumpAck(netmote, NAV, SESSION, seq16));
        }

        Air exfil(int origin, int seq16, Line line) {
            return put(Message.AM_EXFIL, 0x007E, new Message.Exfil(origin, NAV, SESSION, 2, seq16, line));
        }

        Air put(int am, int dest, Message m) {
            out.writeBytes(FrameEncoder.encode(Packet.tinyos1(am, dest, 0x7D, m.encodePayload())));
            return this;
        }

        Path write(Path p) throws Exception {
            Files.write(p, out.toByteArray());
            return p;
        }
    }

    static Line line(long seq) {
        if (seq == 0) {
            return new Line.Header(0, NAV, 3000, 0, 0, 1000);
        }
        return new Line.Sample(Line.SampleKind.MAX, (int) (seq * 7), 1, 2, 1100, 3, 4, (int) (seq % 1000));
    }

    /** Lines 0..n-1 each sent once to {@code netmote} and acknowledged. */
    static Air dumpAll(Air a, int netmote, long from, long to) {
        for (long s = from; s <= to; s++) {
            a.dump(netmote, (int) (s & 0xFFFF), line(s)).ack(netmote, (int) (s & 0xFFFF));
        }
        return a;
    }

    static Air exfilAll(Air a, int origin, long from, long to) {
        for (long s = from; s <= to; s++) {
            a.exfil(origin, (int) (s & 0xFFFF), line(s));
        }
        return a;
    }

    static JsonNode json(Run r) throws Exception {
        return new ObjectMapper().readTree(r.out());
    }

    @Test
    void nothingMissingExitsZero() throws Exception {
        Path l = dumpAll(new Air(), 101, 0, 99).write(dir.resolve("l.uart"));
        Path r = exfilAll(new Air(), 101, 0, 99).write(dir.resolve("r.uart"));
        Run run = cli("compare", l.toString(), r.toString(), "--json");
        assertThat(run.exit()).isZero();
        JsonNode s = json(run).get("sessions").get(0);
        assertThat(s.get("navmote").asInt()).isEqualTo(NAV);
        assertThat(s.get("session").asInt()).isEqualTo(SESSION);
        assertThat(s.get("downloaded").asLong()).isEqualTo(100);
        assertThat(s.get("received").asLong()).isEqualTo(100);
        assertThat(s.get("missing")).isEmpty();
        assertThat(s.get("duplicates")).isEmpty();
        assertThat(s.get("mismatched")).isEmpty();
        assertThat(s.get("byNetMote").get("101").get("acknowledged").asLong()).isEqualTo(100);
        Run text = cli("compare", l.toString(), r.toString());
        assertThat(text.exit()).isZero();
        assertThat(text.out()).contains("nothing missing");
    }

    @Test
    void missingRangesAndWhereTheyWereStored() throws Exception {
        Air l = dumpAll(new Air(), 101, 0, 49);
        dumpAll(l, 102, 50, 99);
        Air r = exfilAll(new Air(), 101, 0, 9);
        exfilAll(r, 101, 20, 49); // 10..19 lost on 101
        exfilAll(r, 102, 50, 94); // 95..99 lost on 102
        Run run = cli(
                "compare",
                l.write(dir.resolve("l")).toString(),
                r.write(dir.resolve("r")).toString(),
                "--json");
        assertThat(run.exit()).isEqualTo(1);
        JsonNode s = json(run).get("sessions").get(0);
        assertThat(s.get("missing").toString()).isEqualTo("[[10,19],[95,99]]");
        assertThat(s.get("byNetMote").get("101").get("missing").asLong()).isEqualTo(10);
        assertThat(s.get("byNetMote").get("101").get("missingRanges").toString())
                .isEqualTo("[[10,19]]");
        assertThat(s.get("byNetMote").get("102").get("missingRanges").toString())
                .isEqualTo("[[95,99]]");
        assertThat(json(run).get("exitStatus").asInt()).isEqualTo(1);
    }

    @Test
    void retransmissionAfterLostAckIsNotADuplicateButTwoCopiesAre() throws Exception {
        Air l = new Air();
        dumpAll(l, 101, 0, 4);
        // line 5: stored by 101, ack lost for the NavMote (the listener heard it), sent again to 102
        l.dump(101, 5, line(5))
                .ack(101, 5)
                .dump(101, 5, line(5))
                .dump(102, 5, line(5))
                .ack(102, 5);
        // line 6: the NavMote sent it twice to 101 (first ack lost), 101 stored it once
        l.dump(101, 6, line(6)).ack(101, 6).dump(101, 6, line(6)).ack(101, 6);
        dumpAll(l, 102, 7, 9);
        Air r = exfilAll(new Air(), 101, 0, 6);
        r.exfil(102, 5, line(5)); // the second copy of line 5, from 102
        exfilAll(r, 102, 7, 9);
        Run run = cli(
                "compare",
                l.write(dir.resolve("l")).toString(),
                r.write(dir.resolve("r")).toString(),
                "--json");
        assertThat(run.exit()).isZero();
        JsonNode s = json(run).get("sessions").get(0);
        assertThat(s.get("duplicates").toString()).isEqualTo("[5]");
        assertThat(s.get("duplicateCopies").get("5").asInt()).isEqualTo(2);
        Run stats = cli("stats", dir.resolve("l").toString(), "--json");
        JsonNode st = json(stats).get("sessions").get(0);
        assertThat(st.get("retransmitted").asLong()).isEqualTo(2);
        assertThat(st.get("transmissions").asLong()).isEqualTo(13);
        assertThat(st.get("ackedByNetMote").get("101").asLong()).isEqualTo(7);
        assertThat(st.get("ackedByNetMote").get("102").asLong()).isEqualTo(4);
        Run perLine = cli("stats", dir.resolve("l").toString(), "--lines");
        assertThat(perLine.out().lines())
                .contains("0x8001,2,5,35,M,3,101;101;102,101;102", "0x8001,2,6,42,M,2,101;101,101");
    }

    @Test
    void mismatchedBytesPerLineSeq() throws Exception {
        Air l = dumpAll(new Air(), 101, 0, 19);
        Air r = exfilAll(new Air(), 101, 0, 19);
        Line bad = new Line.Sample(Line.SampleKind.MAX, 7 * 12, 1, 2, 1100 ^ 0x40, 3, 4, 12);
        r.exfil(101, 12, bad); // a second, corrupted copy of line 12
        Run run = cli(
                "compare",
                l.write(dir.resolve("l")).toString(),
                r.write(dir.resolve("r")).toString(),
                "--json");
        JsonNode s = json(run).get("sessions").get(0);
        assertThat(s.get("mismatched").toString()).isEqualTo("[12]");
        assertThat(s.get("duplicates").toString()).isEqualTo("[12]");
        JsonNode m = s.get("mismatches").get(0);
        assertThat(m.get("goodCopies").asInt()).isEqualTo(1);
        assertThat(m.get("origins").toString()).isEqualTo("[101]");
        assertThat(run.exit()).isZero();
    }

    @Test
    void lineSeqWrapIsUnwrappedTheSameOnBothSides() throws Exception {
        long last = 65536 + 300;
        Air l = dumpAll(new Air(), 101, 0, last);
        Air r = new Air();
        exfilAll(r, 101, 65536 + 10, last); // the NetMote after the wrap arrives first
        exfilAll(r, 101, 0, 65530);
        Run run = cli(
                "compare",
                l.write(dir.resolve("l")).toString(),
                r.write(dir.resolve("r")).toString(),
                "--json");
        JsonNode s = json(run).get("sessions").get(0);
        assertThat(s.get("missing").toString()).isEqualTo("[[65531,65545]]");
        assertThat(s.get("downloaded").asLong()).isEqualTo(last + 1);
        assertThat(run.exit()).isEqualTo(1);
    }

    @Test
    void listenerOwnLossesAreNotMissing() throws Exception {
        Air l = new Air();
        dumpAll(l, 101, 0, 9);
        dumpAll(l, 101, 15, 19); // the listener heard nothing of 10..14
        Air r = exfilAll(new Air(), 101, 0, 19);
        Run run = cli(
                "compare",
                l.write(dir.resolve("l")).toString(),
                r.write(dir.resolve("r")).toString(),
                "--json");
        JsonNode s = json(run).get("sessions").get(0);
        assertThat(s.get("missing")).isEmpty();
        assertThat(s.get("unheard").toString()).isEqualTo("[[10,14]]");
        assertThat(s.get("unverifiedCount").asLong()).isEqualTo(5);
        assertThat(s.get("unverified").toString()).isEqualTo("[[10,14]]");
        assertThat(run.exit()).isZero();
    }

    @Test
    void theLastLineSentOnceThenSilenceWasAcknowledged() throws Exception {
        // line 9's ack was not heard, but the NavMote did not send it again: it got the ack
        Air l = dumpAll(new Air(), 101, 0, 8).dump(101, 9, line(9));
        Air r = exfilAll(new Air(), 101, 0, 8);
        JsonNode s = json(cli(
                        "compare",
                        l.write(dir.resolve("l")).toString(),
                        r.write(dir.resolve("r")).toString(),
                        "--json"))
                .get("sessions")
                .get(0);
        assertThat(s.get("missing").toString()).isEqualTo("[[9,9]]");
        assertThat(s.get("byNetMote").get("101").get("missingRanges").toString())
                .isEqualTo("[[9,9]]");

        // sent three times without an ack: still on the NavMote
        Air l2 = dumpAll(new Air(), 101, 0, 8)
                .dump(101, 9, line(9))
                .dump(101, 9, line(9))
                .dump(101, 9, line(9));
        JsonNode s2 = json(cli(
                        "compare",
                        l2.write(dir.resolve("l2")).toString(),
                        dir.resolve("r").toString(),
                        "--json"))
                .get("sessions")
                .get(0);
        assertThat(s2.get("missing")).isEmpty();
        assertThat(s2.get("notAcknowledged").toString()).isEqualTo("[[9,9]]");

        // ...unless a later NAV_PING says nothing is pending
        l2.put(Message.AM_NAV_PING, 0xFFFF, new Message.NavPing(NAV, SESSION, 0, 80));
        JsonNode s3 = json(cli(
                        "compare",
                        l2.write(dir.resolve("l3")).toString(),
                        dir.resolve("r").toString(),
                        "--json"))
                .get("sessions")
                .get(0);
        assertThat(s3.get("missing").toString()).isEqualTo("[[9,9]]");
    }

    // ---- bad input ------------------------------------------------------------------------------

    @Test
    void badInputIsOneLineAndExitTwo() throws Exception {
        Path l = dumpAll(new Air(), 101, 0, 9).write(dir.resolve("l"));
        Path r = exfilAll(new Air(), 101, 0, 9).write(dir.resolve("r"));
        Path empty = Files.createFile(dir.resolve("empty"));
        Path junk = Files.write(dir.resolve("junk"), new byte[] {1, 2, 3, 4, 5, 6, 7, 8});
        for (String[] args : List.of(
                new String[] {"compare", dir.resolve("nope").toString(), r.toString()},
                new String[] {"compare", l.toString(), empty.toString()},
                new String[] {"compare", l.toString(), dir.toString()},
                new String[] {"compare", junk.toString(), r.toString()},
                new String[] {"compare", r.toString(), l.toString()},
                new String[] {"compare", l.toString()},
                new String[] {"compare", l.toString(), r.toString(), "--bogus"})) {
            Run run = cli(args);
            assertThat(run.exit()).as(String.join(" ", args)).isEqualTo(2);
            assertThat(run.err())
                    .as(String.join(" ", args))
                    .doesNotContain("Exception")
                    .doesNotContain("\tat ");
            assertThat(run.err().lines().count()).as(run.err()).isBetween(1L, 2L);
            assertThat(run.out()).isEmpty();
        }
        assertThat(cli("compare", r.toString(), l.toString()).err()).contains("is this the RelayMote recording?");
    }

    @Test
    void jsonLinesDumpsAreInputsToo() throws Exception {
        Path l = dumpAll(new Air(), 101, 0, 29).write(dir.resolve("l.uart"));
        Path r = exfilAll(new Air(), 101, 0, 24).write(dir.resolve("r.uart"));
        // a dump of each, as `decode` / SessionRecorder write it
        Path lj = dir.resolve("l.jsonl");
        Path rj = dir.resolve("r.jsonl");
        try (var rec = new org.netconsole.link.record.SessionRecorder(dir.resolve("lrec"))) {
            org.netconsole.link.dump.PacketInput.read(l, rec::onPacket);
        }
        try (var rec = new org.netconsole.link.record.SessionRecorder(dir.resolve("rrec"))) {
            org.netconsole.link.dump.PacketInput.read(r, rec::onPacket);
        }
        Files.move(dir.resolve("lrec/packets.jsonl"), lj);
        Files.move(dir.resolve("rrec/packets.jsonl"), rj);
        Run a = cli("compare", l.toString(), r.toString(), "--json");
        Run b = cli("compare", lj.toString(), rj.toString(), "--json");
        assertThat(json(b).get("sessions")).isEqualTo(json(a).get("sessions"));
        assertThat(json(b).get("sessions").get(0).get("missing").toString()).isEqualTo("[[25,29]]");
        assertThat(json(b).get("listener").get("format").asText()).isEqualTo("jsonl");
    }

    // ---- an independent generator (PROTOCOL.md + paper), exact against its truth --------------------

    static CompareReport compareField(ProtocolField.Result f, Path dir) throws Exception {
        Path l = Files.write(dir.resolve("f-l.uart"), f.listenerCapture());
        Path r = Files.write(dir.resolve("f-r.uart"), f.relayCapture());
        return Compare.standard().run(l, r);
    }

    static TreeSet<Long> expand(List<SeqRange> ranges) {
        TreeSet<Long> s = new TreeSet<>();
        for (SeqRange r : ranges) {
            for (long v = r.first(); v <= r.last(); v++) {
                s.add(v);
            }
        }
        return s;
    }

    @ParameterizedTest(name = "seed {0}: dump {1}, ack {2}, gap {3}, corrupt {4}, exfil loss {5}, dup {6}, uart {7}")
    @CsvSource({
        "1, 0.00, 0.00, 0,  0.000, 0.000, 0.000, 0.000",
        "2, 0.05, 0.03, 0,  0.002, 0.005, 0.003, 0.005",
        "3, 0.10, 0.08, 40, 0.010, 0.010, 0.010, 0.010",
        "4, 0.20, 0.15, 25, 0.020, 0.030, 0.020, 0.030",
        "5, 0.03, 0.02, 0,  0.005, 0.002, 0.002, 0.004",
    })
    void exactOnAnIndependentGeneratorWithALosslessListener(
            long seed, double dump, double ack, int gap, double corrupt, double exfilLoss, double dup, double uart)
            throws Exception {
        ProtocolField.Params p = new ProtocolField.Params(
                seed,
                3000,
                0,
                NAV,
                SESSION,
                List.of(101, 102, 203, 304),
                dump,
                ack,
                2,
                seed % 2 == 0,
                gap,
                corrupt,
                exfilLoss,
                dup,
                uart,
                0.0,
                0,
                seed % 3 == 0);
        ProtocolField.Result f = ProtocolField.run(p);
        SessionComparison s = compareField(f, dir).sessions().get(0);
        assertThat(expand(s.missing())).isEqualTo(f.missing());
        assertThat(new TreeSet<>(s.duplicates())).isEqualTo(f.duplicates());
        assertThat(new TreeSet<>(s.mismatched())).isEqualTo(f.mismatched());
        if (gap > 0 || exfilLoss > 0) {
            assertThat(f.missing()).isNotEmpty(); // the case is not vacuous
        }
    }

    @ParameterizedTest(name = "seed {0}, listener loss {1}")
    @CsvSource({"11, 0.01", "12, 0.03", "13, 0.10"})
    void withALossyListenerOnlyTheUndecidableLinesDiffer(long seed, double listenerLoss) throws Exception {
        ProtocolField.Params p = new ProtocolField.Params(
                seed,
                3000,
                0,
                NAV,
                SESSION,
                List.of(101, 102, 203),
                0.05,
                0.05,
                2,
                true,
                30,
                0.01,
                0.01,
                0.01,
                0.01,
                listenerLoss,
                4,
                false);
        ProtocolField.Result f = ProtocolField.run(p);
        SessionComparison s = compareField(f, dir).sessions().get(0);
        assertThat(new TreeSet<>(s.duplicates())).isEqualTo(f.duplicates()); // relay side only
        // missing: exact, except a last line whose ack the listener did not hear (nothing later was sent)
        TreeSet<Long> missing = expand(s.missing());
        TreeSet<Long> notAcked = expand(s.notAcknowledged());
        assertThat(f.missing()).containsAll(missing);
        TreeSet<Long> undecided = new TreeSet<>(f.missing());
        undecided.removeAll(missing);
        assertThat(notAcked).containsAll(undecided);
        // mismatched: exact where the listener heard the NAV_DUMP; the rest are reported unverified
        assertThat(f.mismatched()).containsAll(s.mismatched());
        TreeSet<Long> unchecked = new TreeSet<>(f.mismatched());
        unchecked.removeAll(s.mismatched());
        assertThat(expand(s.unverified())).containsAll(unchecked);
    }

    @Test
    void exactAcrossTheLineSeqWrap() throws Exception {
        ProtocolField.Params p = new ProtocolField.Params(
                21,
                66_500,
                0,
                NAV,
                SESSION,
                List.of(101, 102),
                0.02,
                0.02,
                2,
                true,
                40,
                0.002,
                0.003,
                0.003,
                0.003,
                0.0,
                0,
                true);
        ProtocolField.Result f = ProtocolField.run(p);
        SessionComparison s = compareField(f, dir).sessions().get(0);
        assertThat(expand(s.missing())).isEqualTo(f.missing());
        assertThat(new TreeSet<>(s.duplicates())).isEqualTo(f.duplicates());
        assertThat(new TreeSet<>(s.mismatched())).isEqualTo(f.mismatched());
        assertThat(f.missing().last()).as("losses after the wrap").isGreaterThan(65535L);
    }

    @Test
    void abandonedLinesAreNotAcknowledgedNotMissing() throws Exception {
        ProtocolField.Params p = new ProtocolField.Params(
                31, 500, 0, NAV, SESSION, List.of(101, 102), 0, 0, 2, true, 0, 0, 0, 0, 0, 0, 5, false);
        ProtocolField.Result f = ProtocolField.run(p);
        CompareReport rep = compareField(f, dir);
        SessionComparison s = rep.sessions().get(0);
        assertThat(s.missing()).isEmpty();
        assertThat(rep.anyMissing()).isFalse();
        // the NavMote stopped dumping with 5 lines to go: the one it kept trying is not acknowledged
        assertThat(f.missing()).isEmpty();
        assertThat(s.notAcknowledged()).containsExactly(new SeqRange(495, 495));
        assertThat(s.downloaded()).isEqualTo(495);
    }
}
