package org.netconsole.link.record;

import com.fasterxml.jackson.core.JsonEncoding;
import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import java.io.ByteArrayOutputStream;
import java.io.Closeable;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.time.Clock;
import java.time.Instant;
import java.time.LocalDateTime;
import java.time.format.DateTimeFormatter;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Consumer;
import org.netconsole.core.msg.ReceivedPacket;
import org.netconsole.link.IoReason;
import org.netconsole.link.dump.DumpFormat;

/**
 * Records field data as it arrives: every byte to {@code capture.uart} (exactly as read, so
 * `decode` can reproduce everything) and every packet to {@code packets.jsonl}. Both files are
 * written straight to the OS on every call (no user-space buffer), so closing the window, a
 * crash or a kill -9 loses nothing already received and leaves an exact prefix of it.
 * Called on the byte source's reader thread.
 *
 * <p>A write that fails (a full disk) never throws at the caller and never leaves a torn line:
 * the file is cut back to its last complete write, the recorder turns {@link RecorderHealth.State#FAILING},
 * tells its health listeners, and retries with every later call. When writes succeed again the hole
 * is marked in the recording itself: a {@link RecordingGap} line in packets.jsonl where the packets
 * are missing, a line in the sidecar {@code capture.uart.gaps} for the raw bytes (docs/DUMP_FORMAT.md).
 */
public final class SessionRecorder implements Closeable {
    public static final String CAPTURE_FILE = "capture.uart";
    public static final String DUMP_FILE = "packets.jsonl";
    public static final String CAPTURE_GAPS_FILE = RecordingGap.sidecarName(CAPTURE_FILE);

    private static final JsonFactory JSON = new JsonFactory();

    /** Opens one of the recording's files for appending; tests inject failing files. */
    interface Opener {
        RecordFile open(Path file) throws IOException;
    }

    /** The few operations the recorder needs of a file opened for appending. */
    interface RecordFile extends Closeable {
        /** Writes all of {@code b}, or throws; may have written part of it when it throws. */
        void writeFully(ByteBuffer b) throws IOException;

        long size() throws IOException;

        void truncate(long size) throws IOException;

        void force() throws IOException;
    }

    private final Path dir;
    private final Clock clock;
    private final Opener opener;
    private final Target capture;
    private final Target dump;
    private RecordFile captureGaps;
    private final List<RecordingGap> pendingNotes = new ArrayList<>();
    private final ByteArrayOutputStream line = new ByteArrayOutputStream(512);
    private final List<Consumer<RecorderHealth>> healthListeners = new CopyOnWriteArrayList<>();
    /** Volatile, read without the lock: the GUI's refresh must not wait for a write in progress. */
    private volatile RecorderHealth health;

    private long bytes;
    private long packets;
    private long streamBytes;
    private long gaps;
    private long bytesMissed;
    private long packetsMissed;
    private String lastError = "";
    private boolean closed;

    /** One recorded file and its open hole, if any. */
    private static final class Target {
        final String name;
        final RecordFile file;
        long good; // length of what was completely written
        boolean failing;
        long gapFrom;
        long gapTo;
        long gapBytes;
        long gapPackets;
        long gapStreamStart;
        String gapError = "";

        Target(String name, RecordFile file) throws IOException {
            this.name = name;
            this.file = file;
            this.good = file.size();
        }
    }

    public SessionRecorder(Path dir) throws IOException {
        this(dir, Clock.systemUTC(), SessionRecorder::openChannel);
    }

    SessionRecorder(Path dir, Clock clock, Opener opener) throws IOException {
        Files.createDirectories(dir);
        this.dir = dir;
        this.clock = clock;
        this.opener = opener;
        this.capture = new Target(CAPTURE_FILE, opener.open(dir.resolve(CAPTURE_FILE)));
        this.dump = new Target(DUMP_FILE, opener.open(dir.resolve(DUMP_FILE)));
        this.health = new RecorderHealth(RecorderHealth.State.OK, dir, "", 0, 0, 0, 0);
    }

    /**
     * A new folder {@code base/yyyy-MM-ddTHH-mm-ss} for one recording session, created atomically:
     * when another recorder (in this or another process) took the name first, the next suffix
     * ({@code -2}, {@code -3}, ...) is tried, so two recorders never share a folder.
     */
    public static SessionRecorder inNewFolder(Path base) throws IOException {
        return new SessionRecorder(newFolder(base, LocalDateTime.now()));
    }

    static Path newFolder(Path base, LocalDateTime now) throws IOException {
        Files.createDirectories(base);
        String stamp = now.format(DateTimeFormatter.ofPattern("yyyy-MM-dd'T'HH-mm-ss"));
        for (int i = 1; i < 100_000; i++) {
            Path dir = base.resolve(i == 1 ? stamp : stamp + "-" + i);
            try {
                return Files.createDirectory(dir);
            } catch (FileAlreadyExistsException taken) {
                // another recorder has this one: next suffix
            }
        }
        throw new IOException(base + ": no free recording folder name for " + stamp);
    }

    public Path folder() {
        return dir;
    }

    /**
     * Tells {@code l} when {@link #health()} changes state (starts failing, resumes); called on the recording thread while the
     * recorder is locked, so it must be quick and must not call back into the recorder.
     */
    public void addHealthListener(Consumer<RecorderHealth> l) {
        healthListeners.add(l);
    }

    public void removeHealthListener(Consumer<RecorderHealth> l) {
        healthListeners.remove(l);
    }

    public RecorderHealth health() {
        return health;
    }

    public void onBytes(byte[] data, int off, int len) {
        onBytes(data, off, len, 0);
    }

    /** Records raw bytes read at {@code timeMicros} (0: now). Never throws on a failed write. */
    public synchronized void onBytes(byte[] data, int off, int len, long timeMicros) {
        if (closed) {
            return;
        }
        streamBytes += len;
        long t = timeMicros != 0 ? timeMicros : nowMicros();
        if (append(capture, ByteBuffer.wrap(data, off, len), null, t, len, -1, streamBytes - len)) {
            bytes += len;
        }
        writePendingNotes();
    }

    /** Records one packet as a dump line. Never throws on a failed write. */
    public synchronized void onPacket(ReceivedPacket p) {
        if (closed) {
            return;
        }
        line.reset();
        try (JsonGenerator g = JSON.createGenerator(line, JsonEncoding.UTF8)) {
            DumpFormat.write(g, p);
        } catch (IOException e) {
            throw new IllegalStateException("writing JSON to memory cannot fail", e);
        }
        line.write('\n');
        long t = p.timeMicros() != 0 ? p.timeMicros() : nowMicros();
        if (append(dump, ByteBuffer.wrap(line.toByteArray()), gapLinePrefix(dump, p.offset()), t, 0, 1, p.offset())) {
            packets++;
        }
    }

    /**
     * Appends {@code data} (after {@code prefix}, the mark of the hole that just ended, if any) in one
     * write; on failure cuts the file back to its last complete write and opens or extends its hole.
     * {@code streamAt}: offset in the RelayMote stream of what is written (a raw chunk, a packet's frame).
     */
    private boolean append(
            Target f, ByteBuffer data, byte[] prefix, long t, long missedBytes, long missedPackets, long streamAt) {
        ByteBuffer b = data;
        if (prefix != null) {
            b = ByteBuffer.allocate(prefix.length + data.remaining())
                    .put(prefix)
                    .put(data)
                    .flip();
        }
        int n = b.remaining();
        try {
            f.file.writeFully(b);
            long at = f.good;
            f.good += n;
            if (f.failing) {
                closeGap(f, at);
            }
            return true;
        } catch (IOException e) {
            String why = IoReason.ofWrite(e);
            try {
                f.file.truncate(f.good); // no torn line, no partial chunk: the file stays an exact prefix
            } catch (IOException again) {
                why = why + "; cannot cut back " + f.name + ": " + IoReason.ofWrite(again);
            }
            if (!f.failing) {
                if (!capture.failing && !dump.failing) {
                    gaps++; // one outage, whichever file it hits first
                }
                f.failing = true;
                f.gapFrom = t;
                f.gapBytes = 0;
                f.gapPackets = 0;
                f.gapStreamStart = streamAt;
            }
            f.gapTo = t;
            f.gapBytes += missedBytes;
            f.gapPackets += Math.max(0, missedPackets);
            f.gapError = why;
            lastError = "cannot write " + f.name + ": " + why;
            if (missedBytes > 0) {
                bytesMissed += missedBytes;
            }
            if (missedPackets > 0) {
                packetsMissed += missedPackets;
            }
            publish();
            return false;
        }
    }

    /** The packets.jsonl line that marks the open hole, ending where the stream is at {@code streamAt}. */
    private byte[] gapLinePrefix(Target f, long streamAt) {
        if (!f.failing) {
            return null;
        }
        return (gapOf(f, -1, streamAt).toJsonLine() + "\n").getBytes(StandardCharsets.UTF_8);
    }

    /** The dump's hole spans the stream from its first missed packet to {@code streamEnd}. */
    private RecordingGap gapOf(Target f, long fileOffset, long streamEnd) {
        long stream = f == dump ? Math.max(0, streamEnd - f.gapStreamStart) : f.gapBytes;
        return new RecordingGap(fileOffset, f.gapFrom, f.gapTo, stream, f == dump ? f.gapPackets : -1, f.gapError);
    }

    private void closeGap(Target f, long fileOffset) {
        if (f == capture) {
            pendingNotes.add(gapOf(f, fileOffset, 0));
        }
        f.failing = false;
        publish();
    }

    /** Writes the sidecar notes of the raw capture's holes, once the disk takes them. */
    private void writePendingNotes() {
        if (pendingNotes.isEmpty()) {
            return;
        }
        try {
            if (captureGaps == null) {
                captureGaps = opener.open(dir.resolve(CAPTURE_GAPS_FILE));
            }
            long size = captureGaps.size();
            StringBuilder sb = new StringBuilder();
            for (RecordingGap g : pendingNotes) {
                sb.append(g.toJsonLine()).append('\n');
            }
            try {
                captureGaps.writeFully(ByteBuffer.wrap(sb.toString().getBytes(StandardCharsets.UTF_8)));
            } catch (IOException e) {
                captureGaps.truncate(size);
                throw e;
            }
            pendingNotes.clear();
            publish();
        } catch (IOException e) {
            // still full: tried again with the next write
        }
    }

    private void publish() {
        RecorderHealth.State s = capture.failing || dump.failing
                ? RecorderHealth.State.FAILING
                : gaps > 0 ? RecorderHealth.State.GAPS : RecorderHealth.State.OK;
        int pending = pendingNotes.size() + (capture.failing ? 1 : 0) + (dump.failing ? 1 : 0);
        RecorderHealth h = new RecorderHealth(
                s, dir, lastError, gaps, bytesMissed, packetsMissed, s == RecorderHealth.State.OK ? 0 : pending);
        boolean changed = h.state() != health.state();
        health = h;
        if (changed) { // listeners hear of transitions, not of every byte missed
            for (Consumer<RecorderHealth> l : healthListeners) {
                l.accept(h);
            }
        }
    }

    private long nowMicros() {
        Instant i = clock.instant();
        return i.getEpochSecond() * 1_000_000L + i.getNano() / 1_000;
    }

    public synchronized long bytes() {
        return bytes;
    }

    public synchronized long packets() {
        return packets;
    }

    /**
     * Marks a hole still open (the packets.jsonl line, the capture's sidecar note) if the disk takes
     * it now, syncs and closes the files; idempotent, and later data is ignored. Throws only when
     * syncing or closing fails.
     */
    @Override
    public synchronized void close() throws IOException {
        if (closed) {
            return;
        }
        closed = true;
        if (dump.failing) {
            append(dump, ByteBuffer.allocate(0), gapLinePrefix(dump, streamBytes), dump.gapTo, 0, 0, streamBytes);
        }
        if (capture.failing) {
            pendingNotes.add(gapOf(capture, capture.good, 0));
            capture.failing = false;
        }
        writePendingNotes();
        publish();
        try (RecordFile c = capture.file;
                RecordFile d = dump.file;
                RecordFile g = captureGaps) {
            c.force();
            d.force();
            if (g != null) {
                g.force();
            }
        }
    }

    static RecordFile openChannel(Path file) throws IOException {
        FileChannel ch =
                FileChannel.open(file, StandardOpenOption.CREATE, StandardOpenOption.WRITE, StandardOpenOption.APPEND);
        return new RecordFile() {
            @Override
            public void writeFully(ByteBuffer b) throws IOException {
                while (b.hasRemaining()) {
                    ch.write(b);
                }
            }

            @Override
            public long size() throws IOException {
                return ch.size();
            }

            @Override
            public void truncate(long size) throws IOException {
                ch.truncate(size);
            }

            @Override
            public void force() throws IOException {
                ch.force(true);
            }

            @Override
            public void close() throws IOException {
                ch.close();
            }
        };
    }
}
