package org.netconsole.bench;

import java.io.ByteArrayOutputStream;
import java.util.List;
import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.msg.PacketDecoder;
import org.netconsole.core.wire.Dialect;
import org.netconsole.core.wire.FrameDecoder;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.core.wire.Packet;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import org.openjdk.jmh.infra.Blackhole;

/**
 * Decode throughput on one thread over a RelayMote-like capture: mostly EXFIL lines, some
 * TELEMETRY, both dialects, a little line noise and a few corrupted frames. Throughput in MB/s is
 * {@code captureBytes / (time per op)}; the capture size is printed by {@link #captureBytes()}.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
@Fork(1)
public class DecodeBenchmark {
    /** Capture size in MiB. */
    @Param("16")
    public int mib;

    private byte[] capture;

    @Setup(Level.Trial)
    public void makeCapture() {
        capture = realisticCapture(mib * 1024 * 1024, 7);
        System.out.println("\ncapture bytes: " + capture.length);
    }

    /** Frame layer only: unescape, CRC, header. */
    @Benchmark
    public long frames(Blackhole bh) {
        FrameDecoder d = new FrameDecoder(bh::consume);
        d.feed(capture, 0, capture.length, 0);
        return d.counters().packets();
    }

    /** Frames plus typed messages and lines: what `decode` and the GUI run. */
    @Benchmark
    public long packets(Blackhole bh) {
        PacketDecoder d = new PacketDecoder(bh::consume);
        d.onBytes(capture, 0, capture.length, 0);
        return d.frameCounters().packets();
    }

    static byte[] realisticCapture(int size, long seed) {
        SplittableRandom rnd = new SplittableRandom(seed);
        ByteArrayOutputStream out = new ByteArrayOutputStream(size + 64);
        int seq = 0;
        while (out.size() < size) {
            Message m;
            if (rnd.nextInt(20) == 0) {
                m = new Message.Telemetry(101 + rnd.nextInt(5), 0, 1, 0x0F, seq & 0xFFFF, seq * 100L, 100, 200, 2,
                        List.of(new Message.Neighbour(0, 200), new Message.Neighbour(0x8001, 90)));
            } else {
                Line l = new Line.Sample(rnd.nextBoolean() ? Line.SampleKind.MAX : Line.SampleKind.MIN, seq * 7,
                        rnd.nextInt(-300, 300), rnd.nextInt(-300, 300), 1000 + rnd.nextInt(-400, 400),
                        rnd.nextInt(-2000, 2000), rnd.nextInt(-2000, 2000), rnd.nextInt(-5000, 5000));
                m = new Message.Exfil(101, 0x8001, 1, 2, seq & 0xFFFF, l);
            }
            seq++;
            Packet p = rnd.nextInt(4) == 0
                    ? Packet.tinyos2(m.am(), 0, 101, Dialect.DEFAULT_GROUP, m.encodePayload())
                    : Packet.tinyos1(m.am(), 0, Dialect.DEFAULT_GROUP, m.encodePayload());
            byte[] f = FrameEncoder.encode(p);
            if (rnd.nextInt(200) == 0) {
                f[2 + rnd.nextInt(f.length - 3)] ^= 0x10; // a corrupted frame
            }
            out.writeBytes(f);
            if (rnd.nextInt(100) == 0) {
                byte[] noise = new byte[rnd.nextInt(1, 12)];
                rnd.nextBytes(noise);
                out.writeBytes(noise);
            }
        }
        return out.toByteArray();
    }

    public long captureBytes() {
        return capture.length;
    }
}
