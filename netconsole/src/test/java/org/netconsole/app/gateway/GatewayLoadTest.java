package org.netconsole.app.gateway;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.link.Await;
import org.netconsole.app.link.ReconnectPolicy;
import org.netconsole.app.link.SerialByteSource;
import org.netconsole.app.link.SocatPty;
import org.netconsole.app.sf.SfConnection;
import org.netconsole.app.sf.SfPlatform;
import org.netconsole.app.sf.SfVersion;
import org.netconsole.core.wire.Dialect;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.core.wire.Packet;

import java.io.ByteArrayOutputStream;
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
import java.util.concurrent.locks.LockSupport;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/**
 * Load test of the gateway, loopback only, bounded in time and packet count: a generated
 * RelayMote-like capture is written into one end of a socat pty pair, the gateway reads the other
 * end with SerialByteSource, and N TinyOS SerialForwarder clients (half 1.x, half 2.x) read as
 * fast as they can. Each packet carries a sequence number, so every client checks that it got
 * every packet once, in order, and measures latency from the write into the pty to its arrival.
 *
 * <p>The normal suite runs a 5 s variant at line rate. The full run (docs/PERFORMANCE.md):
 * <pre>
 * mvn -B -o -pl netconsole -am test -Dtest=GatewayLoadTest -Dsurefire.failIfNoSpecifiedTests=false \
 *     -Dgateway.load.seconds=60 -Dgateway.load.clients=10 -Dgateway.load.rate=line
 * </pre>
 * {@code -Dgateway.load.rate=max} writes without pacing to find the gateway's ceiling (drops are then
 * reported, not failed). The report goes to {@code netconsole/target/gateway-load.txt}.
 */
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
        Report r = run(dir, seconds, clients, line, maxPackets);
        String text = r.text();
        Path out = Path.of("target", "gateway-load.txt");
        Files.createDirectories(out.getParent());
        Files.writeString(out, text);
        System.out.println(text);
        if (line) {
            assertThat(r.lost).as("packets lost by live clients at line rate").isZero();
            assertThat(r.dropped).isZero();
            assertThat(r.duplicatesOrReordered).isZero();
            assertThat(r.decoded).isEqualTo(r.sent);
            // Client queues are bounded (clients x 4096 packets, about 2 MB for 10): heap that grows
            // by more than 16 MB over the run would be a leak, not buffering.
            assertThat(r.heapEndBytes - r.heapStartBytes).isLessThan(16L << 20);
        }
        assertThat(r.sent).isPositive();
    }

    /** One client: reads, checks the sequence, histograms latency. */
    static final class Client implements Runnable {
        final SfConnection conn;
        final long[] sendNanos;
        final int[] histogram = new int[HISTOGRAM_BUCKETS];
        volatile long received;
        long next;
        long disorder;
        long maxNanos;
        final Thread thread;

        Client(int port, long[] sendNanos, int id) throws IOException {
            Socket s = new Socket();
            s.connect(new InetSocketAddress(InetAddress.getLoopbackAddress(), port));
            conn = SfConnection.connect(s, SfPlatform.MICA2, Duration.ofSeconds(5));
            this.sendNanos = sendNanos;
            thread = new Thread(this, "load-client-" + id);
            thread.setDaemon(true);
        }

        @Override
        public void run() {
            int base = conn.version() == SfVersion.V1 ? 5 : 8;
            try {
                while (true) {
                    byte[] p = conn.readPacket();
                    long now = System.nanoTime();
                    if (p == null) {
                        continue;
                    }
                    int o = base + 8;
                    long seq = (p[o] & 0xFFL) | (p[o + 1] & 0xFFL) << 8 | (p[o + 2] & 0xFFL) << 16 | (p[o + 3] & 0xFFL) << 24;
                    if (seq != next) {
                        disorder++;
                    }
                    next = seq + 1;
                    long lat = now - sendNanos[(int) seq];
                    maxNanos = Math.max(maxNanos, lat);
                    histogram[(int) Math.min(HISTOGRAM_BUCKETS - 1, Math.max(0, lat / HISTOGRAM_BUCKET_NANOS))]++;
                    received++;
                }
            } catch (IOException e) {
                // closed at the end of the run
            }
        }
    }

    record Report(int seconds, int clients, boolean line, long sent, long bytes, double elapsedS, long decoded, long crcErrors, long delivered,
                  long lost, long dropped, long duplicatesOrReordered, double p50Ms, double p99Ms, double p999Ms,
                  double maxMs, long heapStartBytes, long heapMaxBytes, long heapEndBytes, double cpuPercent) {
        String text() {
            return String.format(Locale.ROOT, """
                    gateway load test: %d clients (half TinyOS 1.x, half 2.x), %s, %d s requested, %.1f s run
                      serial in : %d packets, %d bytes written (%.0f packets/s, %.0f bytes/s); gateway decoded %d, CRC errors %d
                      delivered : %d packets to clients (%.0f packets/s), lost %d, dropped %d, out of order %d
                      latency   : p50 %.2f ms, p99 %.2f ms, p99.9 %.2f ms, max %.2f ms (pty write -> client socket read)
                      heap used after GC: start %.1f MiB, max after any GC during the run %.1f MiB, end %.1f MiB
                      process CPU: %.0f%% of one core (gateway, %d clients and the feeder in one JVM; socat not counted)
                    """, clients, line ? "line rate (57600 baud 8N1, 5760 bytes/s)" : "unpaced (as fast as the pty takes it)",
                    seconds, elapsedS, sent, bytes, sent / elapsedS, bytes / elapsedS, decoded, crcErrors, delivered, delivered / elapsedS,
                    lost, dropped, duplicatesOrReordered, p50Ms, p99Ms, p999Ms, maxMs, heapStartBytes / 1048576.0,
                    heapMaxBytes / 1048576.0, heapEndBytes / 1048576.0, cpuPercent, clients);
        }
    }

    /** RelayMote-like traffic: EXFIL-shaped (24-byte payload) 1.x and 2.x packets with a sequence number. */
    static byte[] frame(long seq) {
        byte[] payload = new byte[24];
        payload[0] = (byte) (100 + seq % 7); // origin NetMote
        payload[2] = 0x01;
        payload[3] = (byte) 0x80; // navmote 0x8001
        payload[4] = 1; // session
        payload[5] = (byte) (1 + seq % 3); // hops
        payload[6] = (byte) seq;
        payload[7] = (byte) (seq >> 8); // lineSeq
        for (int i = 0; i < 4; i++) {
            payload[8 + i] = (byte) (seq >> (8 * i));
        }
        payload[12] = 0x7E; // exercises escaping
        Packet p = seq % 4 == 3 ? Packet.tinyos2(0x34, 0x0000, 0x0065, 0x7D, payload)
                : Packet.tinyos1(0x34, 0x007E, 0x7D, payload);
        return FrameEncoder.encode(p);
    }

    static Report run(Path dir, int seconds, int nClients, boolean line, int maxPackets) throws Exception {
        MemoryMXBean mem = ManagementFactory.getMemoryMXBean();
        var os = (com.sun.management.OperatingSystemMXBean) ManagementFactory.getOperatingSystemMXBean();
        long cap = line ? (long) (seconds + 5) * LINE_BYTES_PER_SECOND / 30 + 1000 : maxPackets;
        long[] sendNanos = new long[(int) Math.min(cap, maxPackets)];
        List<String> log = new ArrayList<>();
        try (SocatPty pty = new SocatPty(dir)) {
            ReconnectPolicy policy = ReconnectPolicy.DEFAULT;
            SerialByteSource link = new SerialByteSource(pty.a().toString(), 57600, policy, Clock.systemUTC());
            SerialByteSource feeder = new SerialByteSource(pty.b().toString(), 57600, policy, Clock.systemUTC());
            Gateway g = new Gateway(GatewayConfig.defaults().withPorts(0, 0).withWrite(false, Dialect.TINYOS1), null,
                    l -> {
                        synchronized (log) {
                            log.add(l);
                        }
                    });
            try (link; feeder; g) {
                g.start();
                link.start(g);
                feeder.start(new org.netconsole.app.link.CollectingSink());
                List<Client> clients = new ArrayList<>();
                for (int i = 0; i < nClients; i++) {
                    Client c = new Client(g.port(i % 2 == 0 ? SfVersion.V1 : SfVersion.V2), sendNanos, i);
                    clients.add(c);
                    c.thread.start();
                }
                Await.until("clients", Duration.ofSeconds(10), () -> g.status().clients().size() == nClients);
                System.gc();
                long heapStart = mem.getHeapMemoryUsage().getUsed();
                long heapMax = heapStart;
                long cpu0 = os.getProcessCpuTime();
                long t0 = System.nanoTime();
                long end = t0 + Duration.ofSeconds(seconds).toNanos();
                long nextGc = t0 + Duration.ofSeconds(5).toNanos();
                long sent = 0;
                long bytes = 0;
                ByteArrayOutputStream chunk = new ByteArrayOutputStream();
                List<Long> chunkSeqs = new ArrayList<>();
                while (System.nanoTime() < end && sent < sendNanos.length) {
                    chunk.reset();
                    chunkSeqs.clear();
                    // Line rate: one frame per write, paced by bytes; unpaced: 4 KiB writes.
                    int target = line ? 1 : 4096;
                    while ((line ? chunkSeqs.isEmpty() : chunk.size() < target) && sent + chunkSeqs.size() < sendNanos.length) {
                        long seq = sent + chunkSeqs.size();
                        chunk.writeBytes(frame(seq));
                        chunkSeqs.add(seq);
                    }
                    if (line) {
                        long due = t0 + bytes * 1_000_000_000L / LINE_BYTES_PER_SECOND;
                        long wait = due - System.nanoTime();
                        if (wait > 0) {
                            LockSupport.parkNanos(wait);
                        }
                    }
                    long now = System.nanoTime();
                    for (long s : chunkSeqs) {
                        sendNanos[(int) s] = now;
                    }
                    feeder.write(chunk.toByteArray());
                    sent += chunkSeqs.size();
                    bytes += chunk.size();
                    if (now > nextGc) {
                        // Live heap as the last collection left it; forcing a GC here would add
                        // its pause to the latency being measured.
                        heapMax = Math.max(heapMax, heapAfterLastGc());
                        nextGc = now + Duration.ofSeconds(1).toNanos();
                    }
                }
                long totalSent = sent;
                try {
                    Await.until("clients drain", Duration.ofSeconds(30),
                            () -> clients.stream().allMatch(c -> c.received >= totalSent
                                    || g.status().dropped() > 0));
                    Await.until("last packets", Duration.ofSeconds(2),
                            () -> clients.stream().allMatch(c -> c.received >= totalSent));
                } catch (AssertionError timedOut) {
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
                long lost = 0;
                long disorder = 0;
                int[] all = new int[HISTOGRAM_BUCKETS];
                double maxMs = 0;
                for (Client c : clients) {
                    delivered += c.received;
                    lost += Math.max(0, totalSent - c.received);
                    disorder += c.disorder;
                    maxMs = Math.max(maxMs, c.maxNanos / 1e6);
                    for (int i = 0; i < HISTOGRAM_BUCKETS; i++) {
                        all[i] += c.histogram[i];
                    }
                }
                return new Report(seconds, nClients, line, totalSent, bytes, elapsed, st.decoder().packets(),
                        st.decoder().crcErrors(), delivered, lost, st.dropped(),
                        disorder, pct(all, 0.5), pct(all, 0.99), pct(all, 0.999), maxMs, heapStart, heapMax, heapEnd,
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
