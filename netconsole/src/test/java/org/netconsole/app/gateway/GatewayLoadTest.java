package org.netconsole.app.gateway;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryMXBean;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Clock;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.atomic.AtomicLongArray;
import java.util.concurrent.locks.LockSupport;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.core.wire.Dialect;
import org.netconsole.core.wire.Frame;
import org.netconsole.core.wire.FrameDecoder;
import org.netconsole.core.wire.Packet;
import org.netconsole.link.sf.SfConnection;
import org.netconsole.link.sf.SfPackets;
import org.netconsole.link.sf.SfPlatform;
import org.netconsole.link.sf.SfVersion;
import org.netconsole.link.source.ReconnectPolicy;
import org.netconsole.link.source.SerialByteSource;
import org.netconsole.link.source.SocatPty;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.ScenarioSpec;

/**
 * Load test of the gateway, loopback only, bounded in time and packet count: a RelayMote capture
 * (the simulator's 3-lap track walk with the field loss profile, or any capture given with
 * {@code -Dgateway.load.capture=PATH}) is replayed, looped, into one end of a socat pty pair; the
 * gateway reads the other end with SerialByteSource, and N TinyOS SerialForwarder clients (half
 * 1.x, half 2.x) read as fast as they can. Every client compares each packet it gets with the
 * packet the capture holds at that place (in its own version's form), so a lost, duplicated or
 * reordered packet shows up, and measures latency from the write into the pty to its arrival.
 *
 * <p>Tagged "load": the normal suite leaves it out; {@code mvn -B -Pload verify} (which .ci/run runs
 * after the suite) runs the 5 s variant at line rate. The full run (docs/PERFORMANCE.md):
 * <pre>
 * mvn -B -Pload -pl netconsole -am test -Dtest=GatewayLoadTest -Dsurefire.failIfNoSpecifiedTests=false \
 *     -Dgateway.load.seconds=60 -Dgateway.load.clients=10 -Dgateway.load.rate=line
 * </pre>
 * {@code -Dgateway.load.rate=max} writes without pacing to find the gateway's ceiling (drops are then
 * reported, not failed). The report goes to {@code netconsole/target/gateway-load.txt}.
 */
@Tag("load")
class GatewayLoadTest {
    /** 57600 baud, 8N1: 10 bits a byte on the wire. */
    static final int LINE_BYTES_PER_SECOND = 57600 / 10;

    static final long HISTOGRAM_BUCKET_NANOS = 10_000; // 10 us
    static final int HISTOGRAM_BUCKETS = 200_000; // up to 2 s

    @TempDir
    Path dir;

    @Test
    void tenClientsGetEveryPacketAtLineRate() throws Exception {
        assumeTrue(SocatPty.available(), "socat is not installed (apt-get install socat)");
        int seconds = Integer.getInteger("gateway.load.seconds", 5);
        int clients = Integer.getInteger("gateway.load.clients", 10);
        boolean line = !"max".equalsIgnoreCase(System.getProperty("gateway.load.rate", "line"));
        int maxPackets = Integer.getInteger("gateway.load.maxPackets", 3_000_000);
        String capturePath = System.getProperty("gateway.load.capture", "");
        Capture capture = capturePath.isEmpty()
                ? Capture.simulated()
                : Capture.of(capturePath, Files.readAllBytes(Path.of(capturePath)));
        Report r = run(dir, capture, seconds, clients, line, maxPackets);
        String text = r.text();
        Path out = Path.of("target", "gateway-load.txt");
        Files.createDirectories(out.getParent());
        Files.writeString(out, text);
        System.out.println(text);
        if (line) {
            assertThat(r.lost).as("packets lost by live clients at line rate").isZero();
            assertThat(r.dropped).isZero();
            assertThat(r.mismatched).isZero();
            assertThat(r.decoded).isEqualTo(r.sent);
            // Client queues are bounded (clients x 4096 packets, about 2 MB for 10): heap that grows
            // by more than 16 MB over the run would be a leak, not buffering.
            assertThat(r.heapEndBytes - r.heapStartBytes).isLessThan(16L << 20);
        }
        assertThat(r.sent).isPositive();
    }

    /**
     * A capture cut into chunks that each end with the closing flag of one packet frame, so the
     * feeder knows when each packet went into the pty. The last chunk holds what follows the last
     * packet (maybe nothing).
     */
    record Capture(String name, byte[] bytes, int[] chunkEnds, List<Packet> packets) {
        static Capture simulated() {
            byte[] b = FieldTest.run(ScenarioSpec.track(3), 1L, LossProfile.FIELD, Dialect.TINYOS1)
                    .relayCapture();
            return of("simulator track, 3 laps, seed 1, field loss profile", b);
        }

        static Capture of(String name, byte[] bytes) {
            List<Packet> packets = new ArrayList<>();
            List<Integer> ends = new ArrayList<>();
            int[] at = new int[1];
            FrameDecoder d = new FrameDecoder(f -> {
                if (f.hasPacket()) {
                    packets.add(f.packet());
                    ends.add(at[0] + 1);
                }
            });
            for (int i = 0; i < bytes.length; i++) {
                at[0] = i;
                d.feed(bytes, i, 1, 0);
            }
            if (ends.isEmpty() || ends.get(ends.size() - 1) < bytes.length) {
                ends.add(bytes.length);
            }
            // Looping must not join the tail and the head into an extra (or a lost) packet.
            List<Frame> twice = new ArrayList<>();
            FrameDecoder d2 = new FrameDecoder(twice::add);
            d2.feed(bytes);
            d2.feed(bytes);
            if (d2.counters().packets() != 2L * packets.size()) {
                throw new IllegalArgumentException(name + ": does not loop cleanly");
            }
            return new Capture(
                    name, bytes, ends.stream().mapToInt(Integer::intValue).toArray(), packets);
        }
    }

    /** One client: reads, compares with the capture's packet at that place, histograms latency. */
    static final class Client implements Runnable {
        final SfConnection conn;
        final AtomicLongArray sendNanos;
        final int[] histogram = new int[HISTOGRAM_BUCKETS];
        final byte[][] expected; // this version's form of each capture packet that has one
        final int[] index; // its place among the capture's packets
        final int perLoop;
        volatile long received;
        long mismatched;
        long maxNanos;
        final Thread thread;

        Client(int port, AtomicLongArray sendNanos, Capture capture, int id) throws IOException {
            Socket s = new Socket();
            s.connect(new InetSocketAddress(InetAddress.getLoopbackAddress(), port));
            conn = SfConnection.connect(s, SfPlatform.MICA2, Duration.ofSeconds(5));
            this.sendNanos = sendNanos;
            List<byte[]> exp = new ArrayList<>();
            List<Integer> idx = new ArrayList<>();
            for (int i = 0; i < capture.packets().size(); i++) {
                try {
                    exp.add(SfPackets.toSf(
                            capture.packets().get(i).inDialect(conn.version().dialect(), 0)));
                    idx.add(i);
                } catch (IllegalArgumentException untranslatable) {
                    // not carried to this version
                }
            }
            expected = exp.toArray(byte[][]::new);
            index = idx.stream().mapToInt(Integer::intValue).toArray();
            perLoop = capture.packets().size();
            thread = new Thread(this, "load-client-" + id);
            thread.setDaemon(true);
        }

        /** Packets this client should have after {@code sent} capture packets went out. */
        long expectedAfter(long sent) {
            long loops = sent / perLoop;
            int rest = (int) (sent % perLoop);
            int k = 0;
            while (k < index.length && index[k] < rest) {
                k++;
            }
            return loops * index.length + k;
        }

        @Override
        public void run() {
            try {
                long k = 0;
                while (true) {
                    byte[] p = conn.readPacket();
                    long now = System.nanoTime();
                    if (p == null) {
                        continue;
                    }
                    int slot = (int) (k % expected.length);
                    long global = (k / expected.length) * perLoop + index[slot];
                    if (!java.util.Arrays.equals(p, expected[slot])) {
                        mismatched++;
                    }
                    long lat = now - sendNanos.get((int) global);
                    maxNanos = Math.max(maxNanos, lat);
                    histogram[(int) Math.min(HISTOGRAM_BUCKETS - 1, Math.max(0, lat / HISTOGRAM_BUCKET_NANOS))]++;
                    k++;
                    received = k;
                }
            } catch (IOException | IndexOutOfBoundsException e) {
                // closed at the end of the run (or more packets than were sent: counted as mismatched)
            }
        }
    }

    record Report(
            String capture,
            int seconds,
            int clients,
            boolean line,
            long sent,
            long bytes,
            double elapsedS,
            long decoded,
            long crcErrors,
            long expected,
            long delivered,
            long lost,
            long dropped,
            long mismatched,
            double p50Ms,
            double p99Ms,
            double p999Ms,
            double maxMs,
            long heapStartBytes,
            long heapMaxBytes,
            long heapEndBytes,
            double cpuPercent) {
        String text() {
            return String.format(
                    Locale.ROOT,
                    """
                    gateway load test: %d clients (half TinyOS 1.x, half 2.x), %s, %d s requested, %.1f s run
                      capture   : %s, replayed in a loop
                      serial in : %d packets, %d bytes written (%.0f packets/s, %.0f bytes/s); gateway decoded %d, CRC errors %d
                      delivered : %d of %d packets due to clients (%.0f packets/s), lost %d, dropped %d, wrong or out of place %d
                      latency   : p50 %.2f ms, p99 %.2f ms, p99.9 %.2f ms, max %.2f ms (pty write -> client socket read)
                      heap used after GC: start %.1f MiB, max after any GC during the run %.1f MiB, end %.1f MiB
                      process CPU: %.0f%% of one core (gateway, %d clients and the feeder in one JVM; socat not counted)
                    """,
                    clients,
                    line ? "line rate (57600 baud 8N1, 5760 bytes/s)" : "unpaced (as fast as the pty takes it)",
                    seconds,
                    elapsedS,
                    capture,
                    sent,
                    bytes,
                    sent / elapsedS,
                    bytes / elapsedS,
                    decoded,
                    crcErrors,
                    delivered,
                    expected,
                    delivered / elapsedS,
                    lost,
                    dropped,
                    mismatched,
                    p50Ms,
                    p99Ms,
                    p999Ms,
                    maxMs,
                    heapStartBytes / 1048576.0,
                    heapMaxBytes / 1048576.0,
                    heapEndBytes / 1048576.0,
                    cpuPercent,
                    clients);
        }
    }

    static Report run(Path dir, Capture capture, int seconds, int nClients, boolean line, int maxPackets)
            throws Exception {
        MemoryMXBean mem = ManagementFactory.getMemoryMXBean();
        var os = (com.sun.management.OperatingSystemMXBean) ManagementFactory.getOperatingSystemMXBean();
        long perSecond = line
                ? (long) LINE_BYTES_PER_SECOND * capture.packets().size() / capture.bytes().length + 1
                : Long.MAX_VALUE / 1000;
        int cap = (int) Math.min(maxPackets, line ? perSecond * (seconds + 5) : maxPackets);
        AtomicLongArray sendNanos = new AtomicLongArray(cap);
        List<String> log = new ArrayList<>();
        try (SocatPty pty = new SocatPty(dir)) {
            ReconnectPolicy policy = ReconnectPolicy.DEFAULT;
            SerialByteSource link = new SerialByteSource(pty.a().toString(), 57600, policy, Clock.systemUTC());
            SerialByteSource feeder = new SerialByteSource(pty.b().toString(), 57600, policy, Clock.systemUTC());
            Gateway g =
                    new Gateway(GatewayConfig.defaults().withPorts(0, 0).withWrite(false, Dialect.TINYOS1), null, l -> {
                        synchronized (log) {
                            log.add(l);
                        }
                    });
            try (link;
                    feeder;
                    g) {
                g.start();
                link.start(g);
                feeder.start(new org.netconsole.link.source.CollectingSink());
                List<Client> clients = new ArrayList<>();
                for (int i = 0; i < nClients; i++) {
                    Client c = new Client(g.port(i % 2 == 0 ? SfVersion.V1 : SfVersion.V2), sendNanos, capture, i);
                    clients.add(c);
                    c.thread.start();
                }
                await("clients")
                        .atMost(Duration.ofSeconds(10))
                        .until(() -> g.status().clients().size() == nClients);
                System.gc();
                long heapStart = mem.getHeapMemoryUsage().getUsed();
                long heapMax = heapStart;
                long cpu0 = os.getProcessCpuTime();
                long t0 = System.nanoTime();
                long end = t0 + Duration.ofSeconds(seconds).toNanos();
                long nextSample = t0 + Duration.ofSeconds(1).toNanos();
                long sent = 0;
                long bytes = 0;
                byte[] data = capture.bytes();
                int[] ends = capture.chunkEnds();
                int chunk = 0;
                int start = 0;
                // Line rate: one packet frame per write, paced by bytes; unpaced: writes of at least 4 KiB.
                int minWrite = line ? 1 : 4096;
                while (System.nanoTime() < end && sent < cap) {
                    int from = start;
                    int packetsInWrite = 0;
                    while (start - from < minWrite && sent + packetsInWrite < cap) {
                        int to = ends[chunk];
                        if (to > start) {
                            packetsInWrite += chunk < capture.packets().size() ? 1 : 0;
                        }
                        start = to;
                        chunk++;
                        if (chunk == ends.length) {
                            break;
                        }
                    }
                    if (line) {
                        long due = t0 + bytes * 1_000_000_000L / LINE_BYTES_PER_SECOND;
                        long wait = due - System.nanoTime();
                        if (wait > 0) {
                            LockSupport.parkNanos(wait);
                        }
                    }
                    long now = System.nanoTime();
                    for (int i = 0; i < packetsInWrite; i++) {
                        sendNanos.set((int) (sent + i), now);
                    }
                    feeder.write(java.util.Arrays.copyOfRange(data, from, start));
                    sent += packetsInWrite;
                    bytes += start - from;
                    if (chunk == ends.length) {
                        chunk = 0;
                        start = 0;
                    }
                    if (now > nextSample) {
                        // Live heap as the last collection left it; forcing a GC here would add
                        // its pause to the latency being measured.
                        heapMax = Math.max(heapMax, heapAfterLastGc());
                        nextSample = now + Duration.ofSeconds(1).toNanos();
                    }
                }
                long totalSent = sent;
                try {
                    await("clients drain")
                            .atMost(Duration.ofSeconds(30))
                            .until(() -> clients.stream().allMatch(c -> c.received >= c.expectedAfter(totalSent))
                                    || g.status().dropped() > 0);
                    await("last packets")
                            .atMost(Duration.ofSeconds(2))
                            .until(() -> clients.stream().allMatch(c -> c.received >= c.expectedAfter(totalSent)));
                } catch (org.awaitility.core.ConditionTimeoutException timedOut) {
                    // lost packets are counted below
                }
                double elapsed = (System.nanoTime() - t0) / 1e9;
                long cpu = os.getProcessCpuTime() - cpu0;
                GatewayStatus st = g.status();
                for (Client c : clients) {
                    c.conn.close();
                    c.thread.join(2000);
                }
                System.gc();
                long heapEnd = mem.getHeapMemoryUsage().getUsed();
                heapMax = Math.max(heapMax, heapEnd);
                long delivered = 0;
                long due = 0;
                long lost = 0;
                long mismatched = 0;
                int[] all = new int[HISTOGRAM_BUCKETS];
                double maxMs = 0;
                for (Client c : clients) {
                    long e = c.expectedAfter(totalSent);
                    due += e;
                    delivered += c.received;
                    lost += Math.max(0, e - c.received);
                    mismatched += c.mismatched + Math.max(0, c.received - e);
                    maxMs = Math.max(maxMs, c.maxNanos / 1e6);
                    for (int i = 0; i < HISTOGRAM_BUCKETS; i++) {
                        all[i] += c.histogram[i];
                    }
                }
                return new Report(
                        capture.name(),
                        seconds,
                        nClients,
                        line,
                        totalSent,
                        bytes,
                        elapsed,
                        st.decoder().packets(),
                        st.decoder().crcErrors(),
                        due,
                        delivered,
                        lost,
                        st.dropped(),
                        mismatched,
                        pct(all, 0.5),
                        pct(all, 0.99),
                        pct(all, 0.999),
                        maxMs,
                        heapStart,
                        heapMax,
                        heapEnd,
                        100.0 * cpu / (elapsed * 1e9));
            }
        }
    }

    private static long heapAfterLastGc() {
        long used = 0;
        for (var pool : ManagementFactory.getMemoryPoolMXBeans()) {
            if (pool.getType() == java.lang.management.MemoryType.HEAP && pool.getCollectionUsage() != null) {
                used += pool.getCollectionUsage().getUsed();
            }
        }
        return used;
    }

    private static double pct(int[] h, double q) {
        long n = 0;
        for (int v : h) {
            n += v;
        }
        long want = (long) Math.ceil(q * n);
        long seen = 0;
        for (int i = 0; i < h.length; i++) {
            seen += h[i];
            if (seen >= want && want > 0) {
                return (i + 1) * HISTOGRAM_BUCKET_NANOS / 1e6; // bucket upper edge
            }
        }
        return Double.NaN;
    }
}
