package org.netconsole.app.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.BiConsumer;
import java.util.function.Consumer;
import java.util.function.LongConsumer;
import org.netconsole.core.msg.Field;
import org.netconsole.core.msg.Message;
import org.netconsole.core.msg.MessageType;
import org.netconsole.core.msg.ReceivedPacket;
import org.netconsole.core.reassembly.Reassembler;
import org.netconsole.core.reassembly.SessionLines;
import org.netconsole.core.wire.PacketView;
import org.netconsole.link.cli.Cli;
import org.netconsole.link.dump.PacketInput;

/**
 * Reads captures and dumps into reassembled NavMote sessions for the dead-reckoning commands.
 * Inputs are fed to one reassembler, so a session split over several files (or held by the
 * Listener's capture as well as the RelayMote's) comes out whole. Bad input becomes a
 * {@link Cli.UserException}: one line, non-zero exit.
 */
public final class DrInputs {
    /** Inputs larger than this get a progress bar on stderr. */
    static final long PROGRESS_BYTES = 8L << 20;

    /** What was read: the sessions and, per input, the reader's summary. */
    public record Loaded(
            List<SessionLines> sessions, List<Path> paths, List<PacketInput.Summary> summaries, long exfil) {}

    private DrInputs() {}

    /**
     * Loads the inputs; {@code err} gets a progress bar when they are large (null: never). A capture's lines go
     * from the frames' bytes to the reassembler, with no record per packet.
     */
    public static Loaded load(List<Path> paths, PrintWriter err) {
        return load(paths, err, null);
    }

    /**
     * As {@link #load(List, PrintWriter)}; {@code tap} sees every packet read, in order, with the file it came from
     * (the report's tallies), as a record; null: no tap.
     */
    public static Loaded load(List<Path> paths, PrintWriter err, BiConsumer<Path, ReceivedPacket> tap) {
        long total = 0;
        for (Path p : paths) {
            try {
                total += Files.isRegularFile(p) ? Files.size(p) : 0;
            } catch (IOException e) {
                // reported by the reader below
            }
        }
        Progress bar = err != null && total > PROGRESS_BYTES ? new Progress(err, total) : null;
        // a line copy costs at least an EXFIL payload: no doubling and copying of the columns while reading
        Reassembler r = new Reassembler(total / MessageType.EXFIL.length());
        long[] exfil = {0};
        List<PacketInput.Summary> summaries = new ArrayList<>();
        long done = 0;
        for (Path p : paths) {
            long base = done;
            PacketInput.Summary s;
            Consumer<ReceivedPacket> packets = rp -> {
                if (tap != null) {
                    tap.accept(p, rp);
                }
                if (rp.message() instanceof Message.Exfil x) {
                    r.add(x);
                    exfil[0]++;
                }
            };
            LongConsumer progress = bytes -> {
                if (bar != null) {
                    bar.update(base + bytes);
                }
            };
            try {
                s = tap != null
                        ? PacketInput.read(p, packets, progress)
                        : PacketInput.readMessages(p, (v, type) -> addExfil(r, v, type, exfil), packets, progress);
            } catch (PacketInput.InputException e) {
                throw new Cli.UserException(e.getMessage());
            } catch (IOException e) {
                throw new Cli.UserException(p + ": cannot read (" + e.getMessage() + ")");
            }
            if (s.packets() == 0) {
                throw new Cli.UserException(PacketInput.notOurs(p, s));
            }
            summaries.add(s);
            done += s.bytes();
        }
        if (bar != null) {
            bar.finish();
        }
        if (exfil[0] == 0) {
            throw new Cli.UserException(
                    String.join(", ", paths.stream().map(Path::toString).toList())
                            + ": no NavMote data (no EXFIL lines among the packets)");
        }
        return new Loaded(r.finish(), List.copyOf(paths), summaries, exfil[0]);
    }

    /** An EXFIL message's line, from its bytes (a well-formed payload: {@link MessageType#problem} found nothing). */
    private static void addExfil(Reassembler r, PacketView v, MessageType type, long[] exfil) {
        if (type == MessageType.EXFIL) {
            byte[] b = v.bytes();
            int p = v.payloadStart();
            r.add((int) NAVMOTE.read(b, p), (int) SESSION.read(b, p), (int) LINE_SEQ.read(b, p), b, p + type.lineAt());
            exfil[0]++;
        }
    }

    private static final Field NAVMOTE = exfilField("navmote");
    private static final Field SESSION = exfilField("session");
    private static final Field LINE_SEQ = exfilField("lineSeq");

    private static Field exfilField(String name) {
        return MessageType.EXFIL.fields().list().stream()
                .filter(f -> f.name().equals(name))
                .findFirst()
                .orElseThrow();
    }

    /** A one-line text progress bar, redrawn with a carriage return at most once per percent. */
    static final class Progress {
        private final PrintWriter err;
        private final long total;
        private int shown = -1;

        Progress(PrintWriter err, long total) {
            this.err = err;
            this.total = total;
        }

        void update(long bytes) {
            int pct = (int) Math.min(100, bytes * 100 / Math.max(1, total));
            if (pct != shown) {
                shown = pct;
                int w = pct * 30 / 100;
                err.print(String.format(Locale.ROOT, "\rreading [%s%s] %3d%%", "#".repeat(w), " ".repeat(30 - w), pct));
                err.flush();
            }
        }

        void finish() {
            update(total);
            err.println();
            err.flush();
        }
    }
}
