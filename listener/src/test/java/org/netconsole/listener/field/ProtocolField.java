package org.netconsole.listener.field;

import java.io.ByteArrayOutputStream;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.wire.Dialect;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.core.wire.Packet;

/**
 * A small field generator written from PROTOCOL.md and the paper only (independent of the simulator
 * module): one NavMote session dumped in order, line by line, each line sent until a NetMote
 * acknowledges it, to NetMotes that it switches between after missed acks; EEPROM gaps and bit
 * flips; exfil loss and duplication; a noisy RelayMote UART with corrupted frames in both
 * dialects; and a listener that misses a share of what is on the air. Everything it decides is
 * kept as ground truth per line.
 */
public final class ProtocolField {

    /** The knobs; probabilities are per packet. */
    public record Params(
            long seed,
            int lines,
            int firstLine,
            int navmote,
            int session,
            List<Integer> netmotes,
            double dumpLoss,
            double ackLoss,
            int missesBeforeSwitch,
            boolean netmoteDedupes,
            int eepromGapLines,
            double corruptPerLine,
            double exfilLoss,
            double exfilDup,
            double uartCorrupt,
            double listenerLoss,
            int abandonLast,
            boolean mixedDialects) {
        public static Params clean(long seed, int lines) {
            return new Params(
                    seed, lines, 0, 0x8001, 3, List.of(101, 102, 203), 0, 0, 2, true, 0, 0, 0, 0, 0, 0, 0, false);
        }
    }

    /** Truth about one line. */
    public record LineTruth(long seq, Set<Integer> storedBy, int intactCopies, boolean corrupted, boolean offered) {
        public boolean downloaded() {
            return !storedBy.isEmpty();
        }
    }

    public record Result(byte[] listenerCapture, byte[] relayCapture, Map<Long, LineTruth> truth) {
        public TreeSet<Long> missing() {
            TreeSet<Long> s = new TreeSet<>();
            truth.values().stream()
                    .filter(t -> t.downloaded() && t.intactCopies() == 0)
                    .forEach(t -> s.add(t.seq()));
            return s;
        }

        public TreeSet<Long> duplicates() {
            TreeSet<Long> s = new TreeSet<>();
            truth.values().stream().filter(t -> t.intactCopies() > 1).forEach(t -> s.add(t.seq()));
            return s;
        }

        public TreeSet<Long> mismatched() {
            TreeSet<Long> s = new TreeSet<>();
            truth.values().stream().filter(LineTruth::corrupted).forEach(t -> s.add(t.seq()));
            return s;
        }
    }

    private record Stored(long seq, byte[] bytes) {}

    private ProtocolField() {}

    public static Result run(Params p) {
        Random rnd = new Random(p.seed());
        List<Line> lines = makeLines(p, rnd);
        Map<Long, Set<Integer>> storedBy = new TreeMap<>();
        Map<Integer, List<Stored>> eeprom = new TreeMap<>();
        for (int n : p.netmotes()) {
            eeprom.put(n, new ArrayList<>());
        }
        ByteArrayOutputStream listener = new ByteArrayOutputStream();
        Set<Long> offered = new LinkedHashSet<>();

        int current = -1;
        int misses = 0;
        int lastStoredSeqAt = -1;
        long lastStoredSeq = -1;
        int end = p.lines() - p.abandonLast();
        int idx = 0;
        int abandonTries = 0;
        while (idx < p.lines()) {
            long seq = p.firstLine() + idx;
            if (current < 0) {
                hear(
                        listener,
                        p,
                        rnd,
                        Packet.tinyos1(
                                Message.AM_NAV_PING,
                                0xFFFF,
                                0x7D,
                                new Message.NavPing(p.navmote(), p.session(), Math.min(0xFFFF, p.lines() - idx), 88)
                                        .encodePayload()));
                current = p.netmotes().get(rnd.nextInt(p.netmotes().size()));
                hear(
                        listener,
                        p,
                        rnd,
                        Packet.tinyos1(
                                Message.AM_NAV_PING_REPLY,
                                p.navmote(),
                                0x7D,
                                new Message.NavPingReply(current, 30000, 200).encodePayload()));
                misses = 0;
            }
            Line line = lines.get(idx);
            int seq16 = (int) (seq & 0xFFFF);
            offered.add(seq);
            hear(
                    listener,
                    p,
                    rnd,
                    Packet.tinyos1(
                            Message.AM_NAV_DUMP,
                            current,
                            0x7D,
                            new Message.NavDump(p.navmote(), p.session(), seq16, line).encodePayload()));
            if (idx >= end) {
                // out of range for good: nobody hears it; after a few tries the NavMote stops dumping,
                // keeping this line and the rest in its flash (it never skips a line)
                if (++abandonTries >= 3) {
                    break;
                }
                continue;
            }
            boolean received = rnd.nextDouble() >= p.dumpLoss();
            boolean acked = false;
            if (received) {
                boolean repeat = p.netmoteDedupes() && lastStoredSeqAt == current && lastStoredSeq == seq;
                if (!repeat) {
                    eeprom.get(current).add(new Stored(seq, line.encode()));
                    lastStoredSeqAt = current;
                    lastStoredSeq = seq;
                }
                storedBy.computeIfAbsent(seq, k -> new LinkedHashSet<>()).add(current);
                hear(
                        listener,
                        p,
                        rnd,
                        Packet.tinyos1(
                                Message.AM_NAV_DUMP_ACK,
                                p.navmote(),
                                0x7D,
                                new Message.NavDumpAck(current, p.navmote(), p.session(), seq16).encodePayload()));
                acked = rnd.nextDouble() >= p.ackLoss();
            }
            if (acked) {
                idx++;
                misses = 0;
            } else if (++misses >= p.missesBeforeSwitch()) {
                current = -1;
            }
        }
        // the listener also hears some of the network's own traffic
        for (int n : p.netmotes()) {
            hear(
                    listener,
                    p,
                    rnd,
                    Packet.tinyos1(
                            Message.AM_TELEMETRY,
                            0,
                            0x7D,
                            new Message.Telemetry(n, 0, 1, 0x0F, 1, 1000, n / 100 * 100, n % 100 * 100, 0, List.of())
                                    .encodePayload()));
        }

        // EEPROM faults: one contiguous block lost on the first NetMote; bit flips in channel data
        List<Stored> first = eeprom.get(p.netmotes().get(0));
        if (p.eepromGapLines() > 0 && first.size() > p.eepromGapLines() + 2) {
            int at = 1 + rnd.nextInt(first.size() - p.eepromGapLines() - 1);
            first.subList(at, at + p.eepromGapLines()).clear();
        }
        Map<Long, List<byte[]>> intact = new TreeMap<>();
        // exfil: each NetMote empties its EEPROM in order; the streams interleave at the relay
        List<Integer> order = new ArrayList<>();
        Map<Integer, Integer> pos = new TreeMap<>();
        for (int n : p.netmotes()) {
            pos.put(n, 0);
        }
        ByteArrayOutputStream relay = new ByteArrayOutputStream();
        noise(relay, rnd, 7);
        while (true) {
            order.clear();
            for (int n : p.netmotes()) {
                if (pos.get(n) < eeprom.get(n).size()) {
                    order.add(n);
                }
            }
            if (order.isEmpty()) {
                break;
            }
            int n = order.get(rnd.nextInt(order.size()));
            // a burst of up to 8 lines from one NetMote's 128-line buffer
            for (int k = 0; k < 1 + rnd.nextInt(8) && pos.get(n) < eeprom.get(n).size(); k++) {
                Stored s = eeprom.get(n).get(pos.get(n));
                pos.put(n, pos.get(n) + 1);
                if (rnd.nextDouble() < p.exfilLoss()) {
                    continue;
                }
                byte[] bytes = s.bytes().clone();
                if (bytes[0] != 'H' && rnd.nextDouble() < p.corruptPerLine()) {
                    bytes[4 + rnd.nextInt(12)] ^= (byte) (1 << rnd.nextInt(8)); // channel data only
                }
                int copies = rnd.nextDouble() < p.exfilDup() ? 2 : 1;
                for (int c = 0; c < copies; c++) {
                    Line l = decodeLine(bytes);
                    Message.Exfil e = new Message.Exfil(
                            n, p.navmote(), p.session(), 1 + rnd.nextInt(4), (int) (s.seq() & 0xFFFF), l);
                    Dialect d = p.mixedDialects() && rnd.nextBoolean() ? Dialect.TINYOS2 : Dialect.TINYOS1;
                    Packet pk = d == Dialect.TINYOS1
                            ? Packet.tinyos1(Message.AM_EXFIL, 0x007E, 0x7D, e.encodePayload())
                            : Packet.tinyos2(Message.AM_EXFIL, 0x007E, 0, 0x7D, e.encodePayload());
                    byte[] frame = FrameEncoder.encode(pk);
                    if (rnd.nextDouble() < p.uartCorrupt()) {
                        int i = 2 + rnd.nextInt(frame.length - 4);
                        frame[i] ^= (byte) (1 << rnd.nextInt(8)); // the CRC rejects it
                        if (frame[i] == 0x7E || frame[i] == 0x7D) {
                            frame[i] ^= 0x01;
                        }
                    } else {
                        intact.computeIfAbsent(s.seq(), key -> new ArrayList<>())
                                .add(bytes);
                    }
                    relay.writeBytes(frame);
                    if (rnd.nextInt(50) == 0) {
                        noise(relay, rnd, 1 + rnd.nextInt(20));
                    }
                }
            }
        }

        Map<Long, LineTruth> truth = new TreeMap<>();
        for (int i = 0; i < p.lines(); i++) {
            long seq = p.firstLine() + i;
            byte[] sent = lines.get(i).encode();
            List<byte[]> got = intact.getOrDefault(seq, List.of());
            boolean corrupted = got.stream().anyMatch(b -> !Arrays.equals(b, sent));
            truth.put(
                    seq,
                    new LineTruth(
                            seq, storedBy.getOrDefault(seq, Set.of()), got.size(), corrupted, offered.contains(seq)));
        }
        return new Result(listener.toByteArray(), relay.toByteArray(), truth);
    }

    private static void hear(ByteArrayOutputStream listener, Params p, Random rnd, Packet packet) {
        if (rnd.nextDouble() >= p.listenerLoss()) {
            listener.writeBytes(FrameEncoder.encode(packet));
        }
    }

    private static void noise(ByteArrayOutputStream out, Random rnd, int n) {
        for (int i = 0; i < n; i++) {
            int b = rnd.nextInt(256);
            out.write(b == 0x7E ? 0x00 : b);
        }
    }

    private static Line decodeLine(byte[] b) {
        byte[] payload = new byte[22];
        System.arraycopy(b, 0, payload, 6, 16);
        return ((Message.NavDump) org.netconsole.core.msg.MessageCodec.decode(Message.AM_NAV_DUMP, payload)).line();
    }

    /** Header, calibration event, then extremum lines 3..12 ticks apart: the shape of a real session. */
    static List<Line> makeLines(Params p, Random rnd) {
        List<Line> out = new ArrayList<>(p.lines());
        int tick = 0;
        for (int i = 0; i < p.lines(); i++) {
            long seq = p.firstLine() + i;
            if (seq == 0) {
                out.add(new Line.Header(0, p.navmote(), 3000, 0, 0, 123456));
            } else if (seq == 1) {
                out.add(new Line.Event(0, Line.Event.CALIBRATION_START));
            } else {
                tick += 3 + rnd.nextInt(10);
                boolean max = (seq & 1) == 0;
                out.add(new Line.Sample(
                        max ? Line.SampleKind.MAX : Line.SampleKind.MIN,
                        tick,
                        rnd.nextInt(200) - 100,
                        rnd.nextInt(200) - 100,
                        max ? 1200 + rnd.nextInt(300) : 800 - rnd.nextInt(300),
                        rnd.nextInt(400),
                        rnd.nextInt(400) - 200,
                        4000 + rnd.nextInt(100)));
            }
        }
        return out;
    }
}
