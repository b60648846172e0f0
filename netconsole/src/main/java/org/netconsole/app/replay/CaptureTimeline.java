package org.netconsole.app.replay;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * A raw UART capture (PROTOCOL.md section 1: the bytes exactly as read, no times) as a timeline.
 * A capture has no clock, so time comes from the line rate: at 8N1 every byte takes 10 bit
 * times, 5760 bytes/s at 57600 baud. The capture ends when its file was last written, so the
 * first byte is placed that long before.
 */
public final class CaptureTimeline implements Timeline {
    /** Start bit + 8 data bits + stop bit. */
    public static final int BITS_PER_BYTE_8N1 = 10;
    /** The RelayMote's MICA2 UART (PROTOCOL.md section 1). */
    public static final int BAUD_57600 = 57600;
    /** Replay granularity: 64 bytes is about 11 ms at 57600 baud, finer than a 30 Hz repaint. */
    static final int CHUNK = 64;

    private final String name;
    private final byte[] data;
    private final int baud;
    private final long startMicros;
    private final Path file;

    public CaptureTimeline(String name, byte[] data, int baud, long startMicros) {
        this(name, data, baud, startMicros, null);
    }

    private CaptureTimeline(String name, byte[] data, int baud, long startMicros, Path file) {
        if (baud <= 0) {
            throw new IllegalArgumentException("baud rate must be positive, got " + baud);
        }
        this.name = name;
        this.data = data.clone();
        this.baud = baud;
        this.startMicros = startMicros;
        this.file = file;
    }

    /** Reads a capture file; its start time is its modification time less its duration at {@code baud}. */
    public static CaptureTimeline read(Path file, int baud) throws IOException {
        byte[] data = Files.readAllBytes(file);
        long endMicros = Files.getLastModifiedTime(file).toMillis() * 1000;
        long duration = durationMicros(data.length, baud);
        return new CaptureTimeline(file.getFileName().toString(), data, baud, endMicros - duration, file);
    }

    /** Time to send {@code bytes} bytes at {@code baud}, 8N1. */
    public static long durationMicros(long bytes, int baud) {
        return bytes * BITS_PER_BYTE_8N1 * 1_000_000L / baud;
    }

    /** How many frames with a good CRC the capture holds (0: random bytes, not a capture). */
    public long frames() {
        long[] n = {0};
        org.netconsole.core.wire.FrameDecoder d = new org.netconsole.core.wire.FrameDecoder(f -> n[0]++);
        d.feed(data);
        return n[0];
    }

    @Override
    public java.util.Optional<Path> file() {
        return java.util.Optional.ofNullable(file);
    }

    @Override
    public String describe() {
        return (name.startsWith("demo") ? name : "file:" + name) + " (capture, " + baud + " baud)";
    }

    @Override
    public int size() {
        return (data.length + CHUNK - 1) / CHUNK;
    }

    @Override
    public long timeMicros(int i) {
        long end = Math.min((long) (i + 1) * CHUNK, data.length);
        return startMicros + durationMicros(end, baud);
    }

    @Override
    public int chunk(int i, byte[] buf) {
        int off = i * CHUNK;
        int n = Math.min(CHUNK, data.length - off);
        System.arraycopy(data, off, buf, 0, n);
        return n;
    }

    @Override
    public int maxChunk() {
        return CHUNK;
    }

    @Override
    public long bytes() {
        return data.length;
    }
}
