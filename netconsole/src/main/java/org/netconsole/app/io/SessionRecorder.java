package org.netconsole.app.io;

import com.fasterxml.jackson.core.JsonEncoding;
import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import java.io.ByteArrayOutputStream;
import java.io.Closeable;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.LocalDateTime;
import java.time.format.DateTimeFormatter;
import org.netconsole.core.msg.ReceivedPacket;

/**
 * Records field data as it arrives: every byte to {@code capture.uart} (exactly as read, so
 * `decode` can reproduce everything) and every packet to {@code packets.jsonl}. Both files are
 * written straight to the OS on every call (no user-space buffer), so closing the window, a
 * crash or a kill loses nothing already received. Called on the byte source's reader thread.
 */
public final class SessionRecorder implements Closeable {
    public static final String CAPTURE_FILE = "capture.uart";
    public static final String DUMP_FILE = "packets.jsonl";

    private static final JsonFactory JSON = new JsonFactory();

    private final Path dir;
    private final FileOutputStream capture;
    private final FileOutputStream dump;
    private final ByteArrayOutputStream line = new ByteArrayOutputStream(512);
    private long bytes;
    private long packets;

    public SessionRecorder(Path dir) throws IOException {
        Files.createDirectories(dir);
        this.dir = dir;
        this.capture = new FileOutputStream(dir.resolve(CAPTURE_FILE).toFile(), true);
        this.dump = new FileOutputStream(dir.resolve(DUMP_FILE).toFile(), true);
    }

    /** A new folder {@code base/yyyy-MM-ddTHH-mm-ss} (suffixed if it exists) for one recording session. */
    public static SessionRecorder inNewFolder(Path base) throws IOException {
        String stamp = LocalDateTime.now().format(DateTimeFormatter.ofPattern("yyyy-MM-dd'T'HH-mm-ss"));
        Path dir = base.resolve(stamp);
        for (int i = 2; Files.exists(dir); i++) {
            dir = base.resolve(stamp + "-" + i);
        }
        return new SessionRecorder(dir);
    }

    public Path folder() {
        return dir;
    }

    public synchronized void onBytes(byte[] data, int off, int len) {
        try {
            capture.write(data, off, len);
            bytes += len;
        } catch (IOException e) {
            throw new UncheckedIOException("cannot record to " + dir + ": " + e.getMessage(), e);
        }
    }

    public synchronized void onPacket(ReceivedPacket p) {
        try {
            line.reset();
            try (JsonGenerator g = JSON.createGenerator(line, JsonEncoding.UTF8)) {
                DumpFormat.write(g, p);
            }
            line.write('\n');
            line.writeTo(dump);
            packets++;
        } catch (IOException e) {
            throw new UncheckedIOException("cannot record to " + dir + ": " + e.getMessage(), e);
        }
    }

    public synchronized long bytes() {
        return bytes;
    }

    public synchronized long packets() {
        return packets;
    }

    @Override
    public synchronized void close() throws IOException {
        try (capture; dump) {
            capture.getFD().sync();
            dump.getFD().sync();
        }
    }
}
