package org.netconsole.app.io;

import java.io.BufferedOutputStream;
import java.io.FilterOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.channels.Channels;
import java.nio.channels.FileChannel;
import java.nio.file.DirectoryStream;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.ThreadLocalRandom;
import java.util.regex.Pattern;
import org.netconsole.link.IoReason;

/**
 * An output folder written so that no reader ever sees half a file (docs/DEAD_RECKONING.md,
 * "process outputs"): each file goes to a new temporary file in the same folder (created
 * exclusively, so a symlink planted there is never followed), is synced, and is renamed over its
 * name (a symlink of that name is replaced, not followed). The run's record ({@code summary.json})
 * is removed first and written last: when it is there, it lists exactly the files of its run.
 */
public final class OutputFolder {
    /** The files a run of `process` writes, besides the summary: {@code <navmote>-<session>.csv|geojson}. */
    private static final Pattern OURS = Pattern.compile("[0-9a-f]{4}-\\d+\\.(csv|geojson)");

    private static final String TEMP_PREFIX = ".netconsole-";
    private static final String TEMP_SUFFIX = ".tmp";

    /** Writes a file's content (UTF-8 text, by the formats' own writers). */
    @FunctionalInterface
    public interface Content {
        void write(OutputStream out) throws IOException;
    }

    /** A file that could not be written; the message names it and says why. */
    public static final class WriteException extends IOException {
        WriteException(String message, Throwable cause) {
            super(message, cause);
        }
    }

    private final Path dir;
    private final String record;
    private final List<String> written = new ArrayList<>();

    /**
     * Creates {@code dir} if needed, deletes temporary files a killed run of ours left, and removes the
     * previous run's {@code record} file, so that from now until {@link #writeRecord} the folder says
     * "no complete run".
     */
    public OutputFolder(Path dir, String record) throws IOException {
        this.dir = dir;
        this.record = record;
        try {
            Files.createDirectories(dir);
        } catch (IOException e) {
            throw new WriteException(dir + ": cannot create the output folder (" + IoReason.ofWrite(e) + ")", e);
        }
        try (DirectoryStream<Path> s = Files.newDirectoryStream(dir, TEMP_PREFIX + "*" + TEMP_SUFFIX)) {
            for (Path p : s) {
                if (Files.isRegularFile(p, LinkOption.NOFOLLOW_LINKS)) {
                    Files.deleteIfExists(p);
                }
            }
        }
        try {
            Files.deleteIfExists(dir.resolve(record)); // a symlink is removed itself, never its target
        } catch (IOException e) {
            throw new WriteException(dir.resolve(record) + ": cannot replace (" + IoReason.ofWrite(e) + ")", e);
        }
    }

    public Path dir() {
        return dir;
    }

    /** Writes {@code name} in full, synced, then renames it into place. */
    public void write(String name, Content content) throws WriteException {
        writeFile(dir.resolve(name), content);
        written.add(name);
    }

    /** A file of the run: its name in the folder and what it holds. */
    public record Entry(String name, Content content) {}

    /**
     * Writes the files as {@link #write} does, several at once (one per core: a day's CSV and GeoJSON take about as
     * long each, and each ends in a sync); they are listed as written in the given order. When some fail, the first
     * of them in that order is thrown once every write has ended.
     */
    public void writeAll(List<Entry> files) throws WriteException {
        start(files).await();
    }

    /**
     * Starts the writes of {@link #writeAll} and returns at once (with one core, or one file, it writes them first):
     * the caller works beside them, then {@link Writes#await awaits} them, which lists them and throws as
     * {@link #writeAll} does.
     */
    public Writes start(List<Entry> files) throws WriteException {
        int threads = Math.min(files.size(), Runtime.getRuntime().availableProcessors());
        if (threads <= 1) {
            for (Entry f : files) {
                write(f.name(), f.content());
            }
            return new Writes(files, null, null);
        }
        ExecutorService pool = Executors.newFixedThreadPool(threads, r -> {
            Thread t = new Thread(r, "output-writer");
            t.setDaemon(true);
            return t;
        });
        List<Future<Void>> done = new ArrayList<>();
        for (Entry f : files) {
            done.add(pool.submit(() -> {
                writeFile(dir.resolve(f.name()), f.content());
                return null;
            }));
        }
        return new Writes(files, pool, done);
    }

    /** The writes {@link #start} began. */
    public final class Writes {
        private final List<Entry> files;
        private final ExecutorService pool;
        private final List<Future<Void>> done;

        private Writes(List<Entry> files, ExecutorService pool, List<Future<Void>> done) {
            this.files = files;
            this.pool = pool;
            this.done = done;
        }

        /** Waits for every write to end; when some failed, throws the first of them in the files' order. */
        public void await() throws WriteException {
            if (pool == null) {
                return; // written by start itself
            }
            try {
                Throwable first = null;
                for (int i = 0; i < files.size(); i++) {
                    try {
                        awaitDone(done.get(i));
                        if (first == null) {
                            written.add(files.get(i).name());
                        }
                    } catch (ExecutionException e) {
                        first = first == null ? e.getCause() : first;
                    }
                }
                if (first instanceof WriteException w) {
                    throw w;
                } else if (first instanceof RuntimeException r) {
                    throw r;
                } else if (first instanceof Error err) {
                    throw err; // an OutOfMemoryError among them: the command's own handler says so
                } else if (first != null) {
                    throw new IllegalStateException(first);
                }
            } finally {
                pool.shutdownNow();
            }
        }
    }

    /** Waits for {@code f}, through interrupts (a write in progress is finished, not abandoned half-synced). */
    private static void awaitDone(Future<Void> f) throws ExecutionException {
        boolean interrupted = false;
        try {
            while (true) {
                try {
                    f.get();
                    return;
                } catch (InterruptedException e) {
                    interrupted = true;
                }
            }
        } finally {
            if (interrupted) {
                Thread.currentThread().interrupt();
            }
        }
    }

    /**
     * Writes one file outside a run's folder the same way (the field-test report): in full to a new temporary
     * file beside it, synced, then renamed over its name; on failure nothing is left but what was there before.
     */
    public static void writeFile(Path target, Content content) throws WriteException {
        Path tmp = null;
        try {
            tmp = createTemp(
                    target.toAbsolutePath().getParent(), target.getFileName().toString());
            try (FileChannel ch = FileChannel.open(tmp, StandardOpenOption.WRITE);
                    OutputStream out = new BufferedOutputStream(Channels.newOutputStream(ch), 1 << 16)) {
                content.write(new FilterOutputStream(out) {
                    @Override
                    public void write(byte[] b, int off, int len) throws IOException {
                        out.write(b, off, len);
                    }

                    @Override
                    public void close() throws IOException {
                        flush(); // the content's writer (Jackson's, say) must not close the file before its sync
                    }
                });
                out.flush();
                ch.force(true);
            }
            Files.move(tmp, target, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            tmp = null;
        } catch (IOException e) {
            throw new WriteException("cannot write " + target + ": " + IoReason.ofWrite(e), e);
        } finally {
            if (tmp != null) {
                try {
                    Files.deleteIfExists(tmp);
                } catch (IOException ignored) {
                    // the next run removes it
                }
            }
        }
    }

    /** Writes the run's record last, after the folder's entries are synced. */
    public void writeRecord(Content content) throws WriteException {
        syncDir();
        write(record, content);
        syncDir();
    }

    /** The files written so far, in order. */
    public List<String> written() {
        return List.copyOf(written);
    }

    /** Files that look like outputs of a run but are not this run's: kept, for the caller to report. */
    public List<String> others() throws IOException {
        List<String> out = new ArrayList<>();
        try (DirectoryStream<Path> s = Files.newDirectoryStream(dir)) {
            for (Path p : s) {
                String n = p.getFileName().toString();
                if (OURS.matcher(n).matches() && !written.contains(n)) {
                    out.add(n);
                }
            }
        }
        out.sort(null);
        return out;
    }

    private static Path createTemp(Path dir, String name) throws IOException {
        for (int i = 0; ; i++) {
            Path p = dir.resolve(TEMP_PREFIX + name + "-"
                    + Long.toHexString(ThreadLocalRandom.current().nextLong()) + TEMP_SUFFIX);
            try {
                return Files.createFile(p); // O_CREAT|O_EXCL: never opens what is already there, links included
            } catch (FileAlreadyExistsException e) {
                if (i > 100) {
                    throw e;
                }
            }
        }
    }

    private void syncDir() throws WriteException {
        try (FileChannel d = FileChannel.open(dir, StandardOpenOption.READ)) {
            d.force(true);
        } catch (IOException e) {
            // some platforms cannot sync a directory; the files themselves are synced
        }
    }
}
