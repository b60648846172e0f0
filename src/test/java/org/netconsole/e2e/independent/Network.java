package org.netconsole.e2e.independent;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HexFormat;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;

/**
 * The sensor network of paper III-B.2 as seen from the outside: NAV_PING / NAV_PING_REPLY, the
 * opportunistic dump to several NetMotes with ack loss (NavMote retransmissions, a switch of
 * NetMote after three missed acks or when the subject walks out of range), NetMote EEPROM logs
 * (naive loggers store every copy they receive; contiguous lost pages; bytes corrupted in EEPROM),
 * Exfil per NetMote along its route with bursty (Gilbert-Elliott) loss and duplication at a hop,
 * EXFIL from several NetMotes interleaved, TELEMETRY, then the RelayMote UART (both dialects,
 * noise, corrupted frames, mid-frame start/end) and the sniffer's own capture of the dump.
 */
final class Network {
    static final int AM_PING = 0x30;
    static final int AM_PING_REPLY = 0x31;
    static final int AM_DUMP = 0x32;
    static final int AM_DUMP_ACK = 0x33;
    static final int AM_EXFIL = 0x34;
    static final int AM_TELEMETRY = 0x35;

    /** Losses and faults. Probabilities per packet unless said. */
    record Config(
            double dumpLoss,
            double ackLoss,
            Set<Integer> storesRepeats,
            double gbEnter,
            double gbLeave,
            double lossGood,
            double lossBad,
            double hopDuplicate,
            int corruptInEeprom,
            List<int[]> eepromGaps,
            double relayV2Share,
            double noise,
            double badFrames,
            double sharedFlags,
            double extraEscapes,
            double snifferMiss,
            Wire.Dialect snifferDialect) {
        /** The "2% line loss + duplicates + bad frames". */
        static Config field() {
            return new Config(
                    0.04,
                    0.06,
                    Set.of(203, 410),
                    0.004,
                    0.25,
                    0.004,
                    0.5,
                    0.01,
                    3,
                    List.of(),
                    0.25,
                    0.01,
                    0.01,
                    0.05,
                    0.02,
                    0.03,
                    Wire.Dialect.TINYOS1);
        }

        /** 5% loss (and the caller adds a 40-line contiguous EEPROM gap). */
        static Config harsh(List<int[]> gaps) {
            return new Config(
                    0.08,
                    0.10,
                    Set.of(203, 410),
                    0.008,
                    0.2,
                    0.01,
                    0.55,
                    0.015,
                    5,
                    gaps,
                    0.25,
                    0.02,
                    0.02,
                    0.05,
                    0.02,
                    0.05,
                    Wire.Dialect.TINYOS2);
        }

        static Config lossless() {
            return new Config(0, 0, Set.of(), 0, 1, 0, 0, 0, 0, List.of(), 0, 0, 0, 0, 0, 0, Wire.Dialect.TINYOS1);
        }

        Config withSniffer(double miss, Wire.Dialect d) {
            return new Config(
                    dumpLoss,
                    ackLoss,
                    storesRepeats,
                    gbEnter,
                    gbLeave,
                    lossGood,
                    lossBad,
                    hopDuplicate,
                    corruptInEeprom,
                    eepromGaps,
                    relayV2Share,
                    noise,
                    badFrames,
                    sharedFlags,
                    extraEscapes,
                    miss,
                    d);
        }

        Config withGaps(List<int[]> gaps) {
            return new Config(
                    dumpLoss,
                    ackLoss,
                    storesRepeats,
                    gbEnter,
                    gbLeave,
                    lossGood,
                    lossBad,
                    hopDuplicate,
                    corruptInEeprom,
                    gaps,
                    relayV2Share,
                    noise,
                    badFrames,
                    sharedFlags,
                    extraEscapes,
                    snifferMiss,
                    snifferDialect);
        }

        Config withV2Share(double share) {
            return new Config(
                    dumpLoss,
                    ackLoss,
                    storesRepeats,
                    gbEnter,
                    gbLeave,
                    lossGood,
                    lossBad,
                    hopDuplicate,
                    corruptInEeprom,
                    eepromGaps,
                    share,
                    noise,
                    badFrames,
                    sharedFlags,
                    extraEscapes,
                    snifferMiss,
                    snifferDialect);
        }
    }

    /** A NavMote session to dump: its lines in lineSeq order (index = unwrapped lineSeq). */
    record SessionData(int navmote, int session, List<byte[]> lines) {}

    /** The NavMote meets the network: it may dump lines up to {@code upTo} (exclusive) to these NetMotes. */
    record Contact(int sessionIndex, int upTo, List<Integer> inRange) {}

    /** Per line of one session, what really happened. */
    static final class LineTruth {
        final Set<Integer> storedBy = new TreeSet<>();
        final List<byte[]> relayCopies = new ArrayList<>();
        boolean dumpHeard;
        boolean ackHeard;
        boolean acked;
    }

    /** The outcome: both captures, the conformance truth of the relay capture, and per-line truth. */
    static final class Result {
        byte[] relay;
        byte[] listener;
        List<Wire.Sent> relaySent;
        List<Wire.Sent> listenerSent;
        final Map<Integer, LineTruth[]> truth = new LinkedHashMap<>();
        int relayCorrupted;

        /** The RelayMote side as a JSON Lines dump in docs/DUMP_FORMAT.md's format (written here, not by decode). */
        void writeRelayJsonl(Path file) throws IOException {
            StringBuilder sb = new StringBuilder();
            HexFormat hex = HexFormat.of();
            for (Wire.Sent s : relaySent) {
                sb.append("{\"offset\":")
                        .append(s.offset())
                        .append(",\"dialect\":\"")
                        .append(s.dialect())
                        .append("\",\"am\":")
                        .append(s.am())
                        .append(",\"dest\":")
                        .append(s.dest())
                        .append(",\"src\":")
                        .append(s.src() == null ? "null" : s.src().toString())
                        .append(",\"group\":")
                        .append(s.group())
                        .append(",\"payload\":\"")
                        .append(hex.formatHex(s.payload()))
                        .append("\"}\n");
            }
            Files.writeString(file, sb.toString(), StandardCharsets.UTF_8);
        }
    }

    private final Config cfg;
    private final Random rnd;
    private final Map<Integer, Integer> hops = new TreeMap<>();

    Network(Config cfg, long seed) {
        this.cfg = cfg;
        this.rnd = new Random(seed);
    }

    /** A packet on the air or on a route, before framing. */
    private record Pkt(int am, int dest, int src, byte[] payload, int sessionIndex, int seq) {
        Pkt(int am, int dest, int src, byte[] payload) {
            this(am, dest, src, payload, -1, -1);
        }
    }

    /** EEPROM entry of a NetMote. */
    private record Stored(int sessionIndex, int seq, byte[] line) {}

    Result run(List<SessionData> sessions, List<Contact> contacts) {
        Result res = new Result();
        for (int i = 0; i < sessions.size(); i++) {
            LineTruth[] t = new LineTruth[sessions.get(i).lines().size()];
            for (int k = 0; k < t.length; k++) {
                t[k] = new LineTruth();
            }
            res.truth.put(i, t);
        }
        List<Pkt> air = new ArrayList<>();
        List<Pkt> relay = new ArrayList<>();
        Map<Integer, List<Stored>> eeprom = new TreeMap<>();
        Map<Integer, Integer> exfiltrated = new TreeMap<>();
        int[] next = new int[sessions.size()];
        int telemetrySeq = 0;
        for (Contact c : contacts) {
            SessionData sd = sessions.get(c.sessionIndex());
            LineTruth[] truth = res.truth.get(c.sessionIndex());
            for (int nm : c.inRange()) {
                hops.computeIfAbsent(nm, x -> 1 + rnd.nextInt(4));
                eeprom.computeIfAbsent(nm, x -> new ArrayList<>());
            }
            List<Integer> order = new ArrayList<>(c.inRange());
            int current = 0;
            int pending = c.upTo() - next[c.sessionIndex()];
            air.add(ping(sd, pending));
            for (int nm : order) {
                air.add(new Pkt(
                        AM_PING_REPLY,
                        sd.navmote(),
                        nm,
                        le(nm, 2, 4000 - eeprom.get(nm).size(), 2, 150 + rnd.nextInt(100), 1)));
            }
            int failures = 0;
            int inRangeFor = 150 + rnd.nextInt(300);
            int sentHere = 0;
            while (next[c.sessionIndex()] < c.upTo()) {
                int seq = next[c.sessionIndex()];
                int nm = order.get(current);
                byte[] line = sd.lines().get(seq);
                air.add(new Pkt(
                        AM_DUMP,
                        nm,
                        sd.navmote(),
                        concat(le(sd.navmote(), 2, sd.session(), 1, 0, 1, seq & 0xFFFF, 2), line),
                        c.sessionIndex(),
                        seq));
                sentHere++;
                boolean got = rnd.nextDouble() >= cfg.dumpLoss();
                boolean acked = false;
                if (got) {
                    boolean already = truth[seq].storedBy.contains(nm);
                    if (!already || cfg.storesRepeats().contains(nm)) {
                        eeprom.get(nm).add(new Stored(c.sessionIndex(), seq, line.clone()));
                    }
                    truth[seq].storedBy.add(nm);
                    air.add(new Pkt(
                            AM_DUMP_ACK,
                            sd.navmote(),
                            nm,
                            le(nm, 2, sd.navmote(), 2, sd.session(), 1, seq & 0xFFFF, 2),
                            c.sessionIndex(),
                            seq));
                    acked = rnd.nextDouble() >= cfg.ackLoss();
                }
                if (acked) {
                    truth[seq].acked = true;
                    next[c.sessionIndex()]++;
                    failures = 0;
                } else {
                    failures++;
                }
                // the subject walks on: after three missed acks, or out of this NetMote's range, switch
                if ((failures >= 3 || sentHere >= inRangeFor) && order.size() > 1) {
                    current = (current + 1) % order.size();
                    failures = 0;
                    sentHere = 0;
                    inRangeFor = 150 + rnd.nextInt(300);
                    air.add(ping(sd, c.upTo() - next[c.sessionIndex()]));
                    air.add(new Pkt(
                            AM_PING_REPLY,
                            sd.navmote(),
                            order.get(current),
                            le(order.get(current), 2, 4000, 2, 180, 1)));
                } else if (failures >= 8) {
                    failures = 0; // a lone NetMote: keep trying
                }
            }
            // EEPROM faults, then Exfil of what each NetMote logged since its last exfil, interleaved
            List<List<Pkt>> streams = new ArrayList<>();
            List<Integer> streamNode = new ArrayList<>();
            for (Map.Entry<Integer, List<Stored>> e : eeprom.entrySet()) {
                int nm = e.getKey();
                List<Stored> log = e.getValue();
                int from = exfiltrated.getOrDefault(nm, 0);
                List<Stored> fresh = new ArrayList<>(log.subList(from, log.size()));
                exfiltrated.put(nm, log.size());
                for (int[] gap : cfg.eepromGaps()) {
                    if (gap[0] == nm) {
                        fresh.removeIf(s -> s.seq() >= gap[1] && s.seq() < gap[1] + gap[2]);
                    }
                }
                if (fresh.isEmpty()) {
                    continue;
                }
                List<Pkt> route = new ArrayList<>();
                boolean bad = false;
                for (Stored s : fresh) {
                    bad = bad ? rnd.nextDouble() >= cfg.gbLeave() : rnd.nextDouble() < cfg.gbEnter();
                    if (rnd.nextDouble() < (bad ? cfg.lossBad() : cfg.lossGood())) {
                        continue;
                    }
                    SessionData sx = sessions.get(s.sessionIndex());
                    Pkt p = new Pkt(
                            AM_EXFIL,
                            0x007E,
                            nm,
                            concat(
                                    le(nm, 2, sx.navmote(), 2, sx.session(), 1, hops.get(nm), 1, s.seq() & 0xFFFF, 2),
                                    s.line()),
                            s.sessionIndex(),
                            s.seq());
                    route.add(p);
                    if (rnd.nextDouble() < cfg.hopDuplicate()) {
                        route.add(p); // a hop's ack was lost: the next hop got it twice
                    }
                }
                streams.add(route);
                streamNode.add(nm);
            }
            corruptSomeInEeprom(streams);
            int[] pos = new int[streams.size()];
            int left = streams.stream().mapToInt(List::size).sum();
            int sinceTelemetry = 0;
            while (left > 0) {
                int k = rnd.nextInt(streams.size());
                if (pos[k] >= streams.get(k).size()) {
                    continue;
                }
                int burst = 1 + rnd.nextInt(6);
                for (int b = 0; b < burst && pos[k] < streams.get(k).size(); b++) {
                    relay.add(streams.get(k).get(pos[k]++));
                    left--;
                }
                if (++sinceTelemetry >= 20) {
                    sinceTelemetry = 0;
                    for (int nm : eeprom.keySet()) {
                        relay.add(telemetry(nm, telemetrySeq++, streamNode.contains(nm), sd.navmote()));
                    }
                }
            }
        }
        res.relaySent = new ArrayList<>();
        res.relay = frameRelay(relay, res, sessions);
        res.listener = frameListener(air, res, sessions);
        return res;
    }

    /** Bytes of a few logged lines go bad in EEPROM (channel bytes 4..15); Exfil frames them with a good CRC. */
    private void corruptSomeInEeprom(List<List<Pkt>> streams) {
        int total = streams.stream().mapToInt(List::size).sum();
        if (total == 0) {
            return;
        }
        for (int n = 0; n < cfg.corruptInEeprom(); n++) {
            int k = rnd.nextInt(streams.size());
            List<Pkt> s = streams.get(k);
            if (s.isEmpty()) {
                continue;
            }
            int i = rnd.nextInt(s.size());
            Pkt p = s.get(i);
            byte[] pl = p.payload().clone();
            int at = 8 + 4 + rnd.nextInt(12);
            pl[at] ^= (byte) (1 + rnd.nextInt(255));
            Pkt bad = new Pkt(p.am(), p.dest(), p.src(), pl, p.sessionIndex(), p.seq());
            // every copy of this stored entry is read from the same bad EEPROM cell
            for (int j = 0; j < s.size(); j++) {
                if (s.get(j) == p) {
                    s.set(j, bad);
                }
            }
        }
    }

    private byte[] frameRelay(List<Pkt> pkts, Result res, List<SessionData> sessions) {
        Wire.Stream w = new Wire.Stream(rnd, cfg.extraEscapes());
        if (!pkts.isEmpty()) {
            Pkt p = pkts.get(0);
            w.startMidFrame(Wire.content(Wire.Dialect.TINYOS1, p.am(), p.dest(), p.src(), Wire.GROUP, p.payload()));
        }
        int oversize = 0;
        for (Pkt p : pkts) {
            Wire.Dialect d = rnd.nextDouble() < cfg.relayV2Share() ? Wire.Dialect.TINYOS2 : Wire.Dialect.TINYOS1;
            int dest = d == Wire.Dialect.TINYOS1 ? (rnd.nextInt(4) == 0 ? 0x0000 : 0x007E) : 0x0000;
            if (rnd.nextDouble() < cfg.noise()) {
                w.noise(1 + rnd.nextInt(30));
            }
            if (oversize < 1 && cfg.noise() > 0 && rnd.nextDouble() < 0.002) {
                w.oversize(300);
                oversize++;
            }
            if (rnd.nextDouble() < cfg.badFrames()) {
                w.corruptedFrame(d, p.am(), dest, p.src(), Wire.GROUP, p.payload());
                res.relayCorrupted++;
                continue;
            }
            w.frame(d, p.am(), dest, p.src(), Wire.GROUP, p.payload(), rnd.nextDouble() < cfg.sharedFlags());
            if (p.am() == AM_EXFIL) {
                res.truth.get(p.sessionIndex())[p.seq()].relayCopies.add(Arrays.copyOfRange(p.payload(), 8, 24));
            }
        }
        if (!pkts.isEmpty()) {
            Pkt p = pkts.get(pkts.size() - 1);
            w.endMidFrame(Wire.content(Wire.Dialect.TINYOS1, p.am(), p.dest(), p.src(), Wire.GROUP, p.payload()));
        }
        res.relaySent.addAll(w.sent());
        return w.bytes();
    }

    private byte[] frameListener(List<Pkt> air, Result res, List<SessionData> sessions) {
        Wire.Stream w = new Wire.Stream(rnd, 0);
        for (Pkt p : air) {
            if (rnd.nextDouble() < cfg.snifferMiss()) {
                continue;
            }
            if (cfg.noise() > 0 && rnd.nextDouble() < cfg.noise() / 2) {
                w.noise(1 + rnd.nextInt(10));
            }
            w.frame(cfg.snifferDialect(), p.am(), p.dest(), p.src(), Wire.GROUP, p.payload(), false);
            if (p.am() == AM_DUMP) {
                res.truth.get(p.sessionIndex())[p.seq()].dumpHeard = true;
            } else if (p.am() == AM_DUMP_ACK) {
                res.truth.get(p.sessionIndex())[p.seq()].ackHeard = true;
            }
        }
        res.listenerSent = w.sent();
        return w.bytes();
    }

    private Pkt ping(SessionData sd, int pending) {
        return new Pkt(
                AM_PING,
                0xFFFF,
                sd.navmote(),
                le(sd.navmote(), 2, sd.session(), 1, Math.min(pending, 0xFFFF), 2, 87, 1));
    }

    private Pkt telemetry(int nm, int seq, boolean exfiltrating, int navmote) {
        int col = nm / 100;
        int row = nm % 100;
        byte[] head = le(
                nm,
                2,
                hops.get(nm) == 1 ? 0 : (nm + 1) % 10000,
                2,
                hops.get(nm),
                1,
                0x0F,
                1,
                seq & 0xFFFF,
                2,
                1_000_000L + seq * 250L,
                4,
                col * 100,
                2,
                row * 100,
                2,
                exfiltrating ? 2 : 0,
                1,
                2,
                1);
        byte[] nb = le(navmote, 2, 120 + rnd.nextInt(100), 1, (nm + 100) % 10000, 2, 200, 1);
        return new Pkt(AM_TELEMETRY, 0x007E, nm, concat(head, nb));
    }

    /** Little-endian fields given as (value, width) pairs. */
    static byte[] le(long... vw) {
        int n = 0;
        for (int i = 1; i < vw.length; i += 2) {
            n += (int) vw[i];
        }
        byte[] b = new byte[n];
        int at = 0;
        for (int i = 0; i < vw.length; i += 2) {
            for (int k = 0; k < vw[i + 1]; k++) {
                b[at++] = (byte) (vw[i] >>> (8 * k));
            }
        }
        return b;
    }

    static byte[] concat(byte[] a, byte[] b) {
        byte[] r = Arrays.copyOf(a, a.length + b.length);
        System.arraycopy(b, 0, r, a.length, b.length);
        return r;
    }

    static int u16(byte[] b, int at) {
        return (b[at] & 0xFF) | (b[at + 1] & 0xFF) << 8;
    }
}
