package org.netconsole.bench;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import org.netconsole.core.msg.PacketDecoder;
import org.netconsole.core.wire.FrameDecoder;
import org.netconsole.link.dump.AsciiBuffer;
import org.openjdk.jmh.infra.Blackhole;

/**
 * DecodeBenchmark's decodes (frames; message records; table-decoded messages; JSON Lines; TinyOS's Packetizer) timed by this
 * thread's CPU time, best of N runs, warmed: on a machine shared with other work the CPU time is
 * what the code costs, where wall time also counts the waits for a core.
 *
 * <pre>java -cp bench/target/benchmarks.jar org.netconsole.bench.DecodeCpuTime [MIB] [RUNS] [TINYOS1_DIR] [MIX]</pre>
 */
public final class DecodeCpuTime {
    private DecodeCpuTime() {}

    public static void main(String[] args) throws Exception {
        int mib = args.length > 0 ? Integer.parseInt(args[0]) : 16;
        int runs = args.length > 1 ? Integer.parseInt(args[1]) : 20;
        String tinyos = args.length > 2 ? args[2] : "";
        WireCapture.Mix mix = WireCapture.Mix.valueOf((args.length > 3 ? args[3] : "tinyos1").toUpperCase());
        byte[] capture = WireCapture.capture(mib * 1024 * 1024, 7, mix);
        Blackhole bh = new Blackhole(
                "Today's password is swordfish. I understand instantiating Blackholes directly is dangerous.");
        ThreadMXBean mx = ManagementFactory.getThreadMXBean();
        System.out.printf(
                "capture %d bytes, %s; best of %d runs, thread CPU time%n",
                capture.length, mix.name().toLowerCase(), runs);
        long frames = best(mx, runs, () -> new FrameDecoder(bh::consume).feed(capture, 0, capture.length, 0));
        long packets = best(mx, runs, () -> new PacketDecoder(bh::consume).onBytes(capture, 0, capture.length, 0));
        long messages = best(mx, runs, () -> ViewDecodes.messages(capture, bh));
        AsciiBuffer out = new AsciiBuffer(1 << 19);
        long json = best(mx, runs, () -> ViewDecodes.jsonLines(capture, out));
        report("frames (framing, CRC, header)", frames, capture.length);
        report("packets (frames + message records)", packets, capture.length);
        report("messages (frames + table, no record)", messages, capture.length);
        report("jsonLines (messages + JSON Lines)", json, capture.length);
        if (!tinyos.isEmpty()) {
            TinyOsPacketizer t = new TinyOsPacketizer();
            t.load(tinyos, capture);
            long p = best(mx, Math.max(3, runs / 4), () -> t.readAll(bh));
            report("TinyOS 1.x Packetizer framing", p, capture.length);
            System.out.printf(
                    "Packetizer / packets: %.1fx, / messages: %.1fx, / frames: %.1fx, / jsonLines: %.1fx%n",
                    (double) p / packets, (double) p / messages, (double) p / frames, (double) p / json);
            t.close();
        }
    }

    private interface Run {
        void run() throws Exception;
    }

    private static long best(ThreadMXBean mx, int runs, Run r) throws Exception {
        long best = Long.MAX_VALUE;
        for (int i = 0; i < runs; i++) {
            long t0 = mx.getCurrentThreadCpuTime();
            r.run();
            best = Math.min(best, mx.getCurrentThreadCpuTime() - t0);
        }
        return best;
    }

    private static void report(String what, long nanos, int bytes) {
        System.out.printf(
                "%-40s %8.1f ms CPU per capture = %6.0f MB/s%n", what, nanos / 1e6, bytes / (nanos / 1e9) / 1e6);
    }
}
