package org.netconsole.bench;

import java.util.concurrent.TimeUnit;
import org.netconsole.core.msg.PacketDecoder;
import org.netconsole.core.wire.FrameDecoder;
import org.netconsole.link.dump.AsciiBuffer;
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
 * Decode throughput on one thread over a RelayMote-like capture ({@link WireCapture}: mostly EXFIL
 * lines, some TELEMETRY, a little line noise and a few corrupted frames; {@code mix} picks the
 * dialects). Throughput in MB/s is {@code captureBytes / (time per op)}; the capture size is
 * printed at the start.
 *
 * <p>{@link #packetizer} runs TinyOS's own Packetizer framing over the same capture, for the
 * side-by-side figure: its classes are not part of this project, so it needs {@code -p
 * tinyos=DIR}, a directory of TinyOS 1.x Java classes built as docs/PERFORMANCE.md describes
 * (with {@code mix=tinyos1}: the 1.x Packetizer reads 1.x frames only). Without it that benchmark
 * fails at its setup and the others run.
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

    /** tinyos1, tinyos2 or mixed (a quarter 2.x frames). */
    @Param("mixed")
    public String mix;

    /** Directory of TinyOS 1.x Java classes, for {@link #packetizer} only. */
    @Param("")
    public String tinyos;

    private byte[] capture;
    private final AsciiBuffer json = new AsciiBuffer(1 << 19);

    @Setup(Level.Trial)
    public void makeCapture() {
        capture = WireCapture.capture(mib * 1024 * 1024, 7, WireCapture.Mix.valueOf(mix.toUpperCase()));
        System.out.println("\ncapture bytes: " + capture.length);
    }

    /** Frame layer only: unescape, CRC, header. */
    @Benchmark
    public long frames(Blackhole bh) {
        FrameDecoder d = new FrameDecoder(bh::consume);
        d.feed(capture, 0, capture.length, 0);
        return d.counters().packets();
    }

    /** Frames plus typed messages and lines as records: what the GUI, the recorder and `process` run. */
    @Benchmark
    public long packets(Blackhole bh) {
        PacketDecoder d = new PacketDecoder(bh::consume);
        d.onBytes(capture, 0, capture.length, 0);
        return d.frameCounters().packets();
    }

    /** Frames plus messages decoded by the layout table where the bytes lie, no record: what `decode` runs. */
    @Benchmark
    public long messages(Blackhole bh) {
        return ViewDecodes.messages(capture, bh);
    }

    /** {@link #messages} and their JSON Lines written into a buffer: `decode`'s whole work on one thread. */
    @Benchmark
    public long jsonLines() {
        return ViewDecodes.jsonLines(capture, json);
    }

    /**
     * TinyOS 1.x's Packetizer on the same bytes: its (private) framing loop {@code readFramedPacket},
     * called on this thread as its reader thread would (no queue hand-off), each packet copied out
     * as {@code Packetizer.run} does. It decodes no messages: this is its whole decode.
     */
    @Benchmark
    public long packetizer(TinyOsPacketizer t, Blackhole bh) throws Exception {
        return t.readAll(bh);
    }

    /** The same Packetizer as Listen and SerialForwarder run it: its reader thread, a queue, readPacket. */
    @Benchmark
    public long packetizerThreaded(TinyOsPacketizer t, Blackhole bh) throws Exception {
        return t.readThreaded(bh);
    }

    byte[] captureBytesArray() {
        return capture;
    }

    public long captureBytes() {
        return capture.length;
    }
}
