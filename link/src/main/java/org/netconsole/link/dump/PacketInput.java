package org.netconsole.link.dump;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.function.Consumer;
import java.util.function.LongConsumer;
import org.netconsole.core.msg.Message;
import org.netconsole.core.msg.MessageType;
import org.netconsole.core.msg.PacketDecoder;
import org.netconsole.core.msg.ReceivedPacket;
import org.netconsole.core.source.ByteSink;
import org.netconsole.core.wire.DecoderCounters;
import org.netconsole.core.wire.Frame;
import org.netconsole.core.wire.FrameDecoder;
import org.netconsole.core.wire.FrameListener;
import org.netconsole.core.wire.PacketView;
import org.netconsole.core.wire.RawFrame;
import org.netconsole.link.cli.types.Plural;
import org.netconsole.link.record.RecordingGap;

/**
 * Reads what the field team brings back: a raw UART capture or a JSON Lines decoded dump (told
 * apart by their first lines, {@link #detect}), delivering packets in stream order on the caller's
 * thread; good-CRC frames that are not packets (a capture's, or a dump's raw-frame lines) go to
 * their own callback. Dump lines are read strictly ({@link DumpLineReader}); rejected lines are
 * counted by reason. Holes the recorder marked (a gap line in a dump, the sidecar {@code X.gaps} of a capture
 * {@code X}) are reported in the summary.
 */
public final class PacketInput {
    private static final int CHUNK = 1 << 16;
    /** How much of a file {@link #detect} looks at. */
    private static final int HEAD = 1 << 20;
    /** How much of the head {@link #detect} reads at first. */
    private static final int STEP = 1 << 17;
    /** A dump line longer than this is not one of ours (ours are under 1 kB). */
    private static final int MAX_LINE = 1 << 16;
    /** How much {@link #detect} gives the frame decoder at a time while the first frame would decide. */
    private static final int DECIDING_PIECE = 1 << 10;

    private PacketInput() {}

    public enum Format {
        CAPTURE,
        JSONL
    }

    /**
     * What a read found.
     *
     * @param frames   frame-level counters (captures) or zero (dumps)
     * @param packets  packets delivered
     * @param badLines dump lines that were not a valid packet object (dumps only)
     * @param malformedMessages packets of a known type whose payload did not fit
     * @param rawFrames good-CRC frames that are not packets (captures), or dump lines recording one
     * @param badLineReasons    badLines by reason ("bad am", "crc mismatch", "trailing data", ...), sorted
     * @param gaps     holes in the recording, as the recorder marked them
     */
    public record Summary(
            Format format,
            long bytes,
            DecoderCounters frames,
            long packets,
            long badLines,
            long malformedMessages,
            long rawFrames,
            Map<String, Long> badLineReasons,
            List<RecordingGap> gaps) {
        public Summary {
            badLineReasons = java.util.Collections.unmodifiableMap(new TreeMap<>(badLineReasons));
            gaps = List.copyOf(gaps);
        }
    }

    /** A file that cannot be read as input; the message is one line for the user. */
    public static final class InputException extends IOException {
        public InputException(String message) {
            super(message);
        }
    }

    public static Summary read(Path path, Consumer<ReceivedPacket> out) throws IOException {
        return read(path, out, b -> {});
    }

    /** Reads {@code path}; {@code progress} gets the bytes read so far, now and then. */
    public static Summary read(Path path, Consumer<ReceivedPacket> out, LongConsumer progress) throws IOException {
        return read(path, out, f -> {}, progress);
    }

    /** Reads {@code path}; {@code raw} gets the good-CRC frames that are not packets, in stream order with the packets. */
    public static Summary read(Path path, Consumer<ReceivedPacket> out, Consumer<RawFrame> raw, LongConsumer progress)
            throws IOException {
        long size = sizeOf(path);
        try {
            return detect(path) == Format.JSONL
                    ? readDump(path, size, out, raw, progress)
                    : readCapture(path, out, raw, progress);
        } catch (java.nio.file.AccessDeniedException e) {
            throw new InputException(path + ": permission denied");
        }
    }

    /**
     * A capture's well-formed messages where their bytes lie: {@code type} is the packet's AM type, its payload
     * checked against the type's layout; the view is valid during the call only.
     */
    public interface Messages {
        void message(PacketView v, MessageType type);
    }

    /**
     * As {@link #read(Path, Consumer, LongConsumer)} with the same summary, but a capture's packets are not made into
     * records (a 24-hour capture's 300,000 packets were 75 MB of them): those of a known type whose payload fits
     * go to {@code messages} as they lie in the frame. A dump's packets are records already: they go to
     * {@code dumpPackets}.
     */
    public static Summary readMessages(
            Path path, Messages messages, Consumer<ReceivedPacket> dumpPackets, LongConsumer progress)
            throws IOException {
        long size = sizeOf(path);
        try {
            if (detect(path) == Format.JSONL) {
                return readDump(path, size, dumpPackets, f -> {}, progress);
            }
            MessageTally tally = new MessageTally(messages);
            FrameDecoder decoder = new FrameDecoder(tally);
            long bytes = feed(path, decoder::feed, progress);
            return captureSummary(path, bytes, decoder.counters(), tally.packets, tally.malformed, tally.raw);
        } catch (java.nio.file.AccessDeniedException e) {
            throw new InputException(path + ": permission denied");
        }
    }

    /** The packets, malformed messages and raw frames of a capture read by {@link #readMessages}. */
    private static final class MessageTally implements FrameListener {
        final Messages messages;
        long packets;
        long malformed;
        long raw;

        MessageTally(Messages messages) {
            this.messages = messages;
        }

        @Override
        public void onPacket(PacketView v) {
            packets++;
            MessageType t = MessageType.of(v.am());
            if (t == null) {
                return; // a packet of a type the protocol does not define: counted, nothing to decode
            }
            // the check MessageCodec makes before it decodes a record: a packet it makes Malformed is counted so here
            if (t.problem(v.bytes(), v.payloadStart(), v.payloadLength()) != null) {
                malformed++;
            } else {
                messages.message(v, t);
            }
        }

        @Override
        public void onFrame(Frame frame) {} // an ack frame: no packet

        @Override
        public void onRawFrame(RawFrame frame) {
            raw++;
        }
    }

    private static long sizeOf(Path path) throws InputException, IOException {
        if (Files.isDirectory(path)) {
            throw new InputException(path + ": is a directory");
        }
        long size;
        try {
            size = Files.size(path);
        } catch (NoSuchFileException e) {
            throw new InputException(path + ": no such file");
        }
        if (size == 0) {
            throw new InputException(path + ": empty file");
        }
        return size;
    }

    /** Whether {@code path} is a readable, non-empty capture (not a dump); false lets {@link #read} say what is wrong. */
    public static boolean isCapture(Path path) {
        try {
            if (!Files.isRegularFile(path) || Files.size(path) == 0) {
                return false;
            }
            try (InputStream in = CaptureBlocks.open(path)) {
                return detect(in, Files.size(path)) == Format.CAPTURE;
            }
        } catch (IOException e) {
            return false;
        }
    }

    /**
     * A dump when, in the first 64 kB that hold a valid dump line or a valid frame (the first megabyte
     * at most; after a UTF-8 byte-order mark, if any), at least one line is a valid dump line and there
     * are at least as many of them as valid frames; anything else is a capture. A capture may begin with any byte, '{' included (it starts mid-frame), and a dump's
     * first line may be damaged, so neither one byte nor one line decides.
     */
    public static Format detect(Path path) throws IOException {
        try (InputStream in = Files.newInputStream(path)) {
            return detect(in, Files.size(path));
        }
    }

    /**
     * {@link #detect(Path)} of a stream of {@code size} bytes. The head is read as the judging needs it, 128 kB
     * first and doubling (nearly every file is decided in the first 64 kB), not the whole megabyte at once: memory touched
     * for the first time costs a short decode's start-up.
     */
    private static Format detect(InputStream in, long size) throws IOException {
        int limit = (int) Math.min(size, HEAD);
        byte[] head = new byte[Math.min(limit, STEP)];
        int loaded = in.readNBytes(head, 0, head.length);
        int start = bomLength(head, loaded);
        DumpLineReader reader = null; // made for the first line that could be one: a capture seldom has any
        long valid = 0;
        long[] frames = {0};
        FrameDecoder decoder = new FrameDecoder(
                new org.netconsole.core.wire.FrameListener() { // not a lambda: decode's start-up
                    @Override
                    public void onFrame(org.netconsole.core.wire.Frame f) {
                        frames[0]++;
                    }
                });
        int from = start;
        int judged = start; // bytes given to the frame decoder so far
        for (int i = start; i <= loaded; i++) {
            if (i == loaded && loaded == head.length && loaded < limit) {
                head = Arrays.copyOf(head, Math.min(limit, 2 * head.length));
                loaded += in.readNBytes(head, loaded, head.length - loaded);
            }
            boolean end = i == loaded;
            if (end && loaded < size) {
                break; // a line cut by the end of the head is not judged
            }
            if (end || head[i] == '\n') {
                if (i - from < MAX_LINE && couldBeObject(head, from, i)) {
                    if (reader == null) {
                        reader = new DumpLineReader();
                    }
                    if (reader.read(head, from, i - from).rejected() == null) {
                        valid++;
                    }
                }
                from = i + 1;
                if (i - judged >= 1 << 16 || end) { // decide on 64 kB when it can be decided there
                    feedUntilDecided(decoder, head, judged, i, valid, frames);
                    judged = i;
                    if (valid > 0 || frames[0] > 0) {
                        break;
                    }
                }
            }
        }
        return valid > 0 && valid >= frames[0] ? Format.JSONL : Format.CAPTURE;
    }

    /**
     * {@code head[from, to)} to the frame decoder. With no valid dump line in it the first frame decides (a capture),
     * so the rest is not decoded: this runs in the interpreter on the main thread before any block can start, and a
     * capture's first frame lies in its first bytes (64 kB decoded there cost about 30 ms of start-up).
     */
    private static void feedUntilDecided(
            FrameDecoder decoder, byte[] head, int from, int to, long valid, long[] frames) {
        if (valid > 0) {
            decoder.feed(head, from, to - from, 0); // lines and frames are counted against each other
            return;
        }
        for (int at = from; at < to && frames[0] == 0; at += DECIDING_PIECE) {
            decoder.feed(head, at, Math.min(DECIDING_PIECE, to - at), 0);
        }
    }

    private static int bomLength(byte[] b, int n) {
        return n >= 3 && (b[0] & 0xFF) == 0xEF && (b[1] & 0xFF) == 0xBB && (b[2] & 0xFF) == 0xBF ? 3 : 0;
    }

    /**
     * Whether {@code b[from, to)} opens with '{' and closes with '}' (blanks aside), as every valid dump
     * line does: other lines are not given to the JSON parser, so a capture is told without loading it.
     */
    private static boolean couldBeObject(byte[] b, int from, int to) {
        while (from < to && (b[from] == ' ' || b[from] == '\t' || b[from] == '\r')) {
            from++;
        }
        while (to > from && (b[to - 1] == ' ' || b[to - 1] == '\t' || b[to - 1] == '\r')) {
            to--;
        }
        return to - from >= 2 && b[from] == '{' && b[to - 1] == '}';
    }

    private static boolean blank(byte[] b, int from, int to) {
        for (int i = from; i < to; i++) {
            if (b[i] != ' ' && b[i] != '\t' && b[i] != '\r') {
                return false;
            }
        }
        return true;
    }

    private static Summary readCapture(
            Path path, Consumer<ReceivedPacket> out, Consumer<RawFrame> raw, LongConsumer progress) throws IOException {
        long[] packets = {0};
        long[] rawFrames = {0};
        PacketDecoder decoder = new PacketDecoder(
                p -> {
                    packets[0]++;
                    out.accept(p);
                },
                f -> {},
                new FrameListener() {
                    @Override
                    public void onFrame(Frame frame) {}

                    @Override
                    public void onRawFrame(RawFrame frame) {
                        rawFrames[0]++;
                        raw.accept(frame);
                    }
                });
        long total = feed(path, decoder, progress);
        return captureSummary(
                path, total, decoder.frameCounters(), packets[0], decoder.malformedMessages(), rawFrames[0]);
    }

    /** A capture's summary, whichever way its packets were read (records or views). */
    private static Summary captureSummary(
            Path path, long bytes, DecoderCounters counters, long packets, long malformed, long raw)
            throws IOException {
        return new Summary(Format.CAPTURE, bytes, counters, packets, 0, malformed, raw, Map.of(), sidecarGaps(path));
    }

    /** The capture's bytes into {@code sink}, a chunk at a time; returns how many. */
    private static long feed(Path path, ByteSink sink, LongConsumer progress) throws IOException {
        long total = 0;
        try (InputStream in = Files.newInputStream(path)) {
            byte[] buf = new byte[CHUNK];
            int n;
            while ((n = in.read(buf)) > 0) {
                sink.onBytes(buf, 0, n, 0L);
                total += n;
                progress.accept(total);
            }
        }
        return total;
    }

    /** The holes the recorder noted for capture {@code path} in its sidecar, if there is one. */
    static List<RecordingGap> sidecarGaps(Path path) {
        Path sidecar =
                path.resolveSibling(RecordingGap.sidecarName(path.getFileName().toString()));
        List<RecordingGap> gaps = new ArrayList<>();
        if (!Files.isRegularFile(sidecar)) {
            return gaps;
        }
        DumpLineReader reader = new DumpLineReader();
        try {
            for (String line : Files.readAllLines(sidecar, StandardCharsets.UTF_8)) {
                RecordingGap g = line.isBlank() ? null : reader.read(line).gap();
                if (g != null) {
                    gaps.add(g);
                }
            }
        } catch (IOException e) {
            // an unreadable sidecar: the capture itself is still read
        }
        return gaps;
    }

    /** Splits the dump into lines on '\n' (no copy for lines inside one buffer) and reads each strictly. */
    private static final class DumpLines {
        final DumpLineReader reader = new DumpLineReader();
        final Consumer<ReceivedPacket> out;
        final Consumer<RawFrame> raw;
        final Map<String, Long> reasons = new TreeMap<>();
        final List<RecordingGap> gaps = new ArrayList<>();
        long packets;
        long bad;
        long malformed;
        long rawFrames;
        byte[] carry = new byte[1024];
        int carried;
        boolean tooLong;

        DumpLines(Consumer<ReceivedPacket> out, Consumer<RawFrame> raw) {
            this.out = out;
            this.raw = raw;
        }

        void bytes(byte[] b, int off, int len) {
            int from = off;
            for (int i = off; i < off + len; i++) {
                if (b[i] == '\n') {
                    if (carried == 0 && !tooLong) {
                        line(b, from, i - from);
                    } else {
                        keep(b, from, i - from);
                        endCarried();
                    }
                    from = i + 1;
                }
            }
            keep(b, from, off + len - from);
        }

        private void keep(byte[] b, int from, int len) {
            if (tooLong || len == 0) {
                return;
            }
            if (carried + len > MAX_LINE) {
                tooLong = true;
                carried = 0;
                return;
            }
            if (carried + len > carry.length) {
                carry = java.util.Arrays.copyOf(carry, Math.max(carried + len, 2 * carry.length));
            }
            System.arraycopy(b, from, carry, carried, len);
            carried += len;
        }

        void endCarried() {
            if (tooLong) {
                reject("line too long");
            } else if (carried > 0) {
                line(carry, 0, carried);
            }
            carried = 0;
            tooLong = false;
        }

        private void line(byte[] b, int from, int len) {
            if (len > MAX_LINE) {
                reject("line too long");
                return;
            }
            if (blank(b, from, from + len)) {
                return;
            }
            DumpLineReader.Result r = reader.read(b, from, len);
            if (r.packet() != null) {
                if (r.packet().message() instanceof Message.Malformed) {
                    malformed++;
                }
                packets++;
                out.accept(r.packet());
            } else if (r.raw() != null) {
                rawFrames++;
                raw.accept(r.raw());
            } else if (r.gap() != null) {
                gaps.add(r.gap());
            } else {
                reject(r.rejected());
            }
        }

        private void reject(String why) {
            bad++;
            reasons.merge(why, 1L, Long::sum);
        }
    }

    private static Summary readDump(
            Path path, long size, Consumer<ReceivedPacket> out, Consumer<RawFrame> raw, LongConsumer progress)
            throws IOException {
        DumpLines lines = new DumpLines(out, raw);
        long read = 0;
        try (InputStream in = Files.newInputStream(path)) {
            byte[] buf = new byte[CHUNK];
            int n;
            boolean first = true;
            while ((n = in.readNBytes(buf, 0, buf.length)) > 0) {
                int skip = first ? bomLength(buf, n) : 0;
                first = false;
                lines.bytes(buf, skip, n - skip);
                read += n;
                progress.accept(Math.min(read, size));
            }
        }
        lines.endCarried(); // a last line without its newline
        progress.accept(size);
        return new Summary(
                Format.JSONL,
                size,
                DecoderCounters.ZERO,
                lines.packets,
                lines.bad,
                lines.malformed,
                lines.rawFrames,
                lines.reasons,
                lines.gaps);
    }

    /**
     * The one line for an input without a single valid packet, the same in every command:
     * "x.uart: not a RelayMote capture or a NetConsole dump (no valid packet in 1,234 bytes)", with
     * the reasons its dump lines were rejected when it was taken for a dump.
     */
    public static String notOurs(Path path, Summary s) {
        StringBuilder why = new StringBuilder();
        if (s.format() == Format.JSONL && s.badLines() > 0) {
            why.append("; ").append(Plural.of(s.badLines(), "dump line")).append(" rejected: ");
            s.badLineReasons()
                    .forEach((k, v) -> why.append(v).append(' ').append(k).append(", "));
            why.setLength(why.length() - 2);
        }
        return path + ": not a RelayMote capture or a NetConsole dump (no valid packet in "
                + Plural.of(s.bytes(), "byte") + why + ")";
    }

    /** One dump line back to a packet, or null when the line is not a valid packet object. */
    public static ReceivedPacket parseDumpLine(String line) {
        return new DumpLineReader().read(line).packet();
    }
}
