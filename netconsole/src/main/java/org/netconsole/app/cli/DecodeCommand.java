package org.netconsole.app.cli;

import java.io.FilterOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.io.PrintWriter;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.Callable;
import org.netconsole.core.wire.DecoderCounters;
import org.netconsole.link.cli.Cli;
import org.netconsole.link.cli.types.InputFile;
import org.netconsole.link.dump.AsciiBuffer;
import org.netconsole.link.dump.CaptureBlocks;
import org.netconsole.link.dump.DumpFormat;
import org.netconsole.link.dump.ListenFormat;
import org.netconsole.link.dump.PacketInput;
import org.netconsole.link.record.RecordingGap;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code decode CAPTURE...}: one JSON object per valid packet on stdout, counters on stderr. */
@Command(
        name = "decode",
        mixinStandardHelpOptions = true,
        description = {
            "Decodes RelayMote UART captures or JSON Lines dumps into JSON Lines on stdout.",
            "One object per valid packet (and per good-CRC frame that is not a packet) in stream order;",
            "counters as one JSON object on stderr.",
            "With --format hex: one line per packet as TinyOS's Listen prints it (\"%%02X \" per byte)."
        },
        exitCodeListHeading = "%nExit status:%n",
        exitCodeList = {
            "0:decoded",
            "2:bad input (missing, empty or foreign file)",
            "3:standard output could not be written (a full disk): the output is incomplete",
            "4:not enough memory",
            "141:the reader of standard output went away (| head)"
        })
public final class DecodeCommand implements Callable<Integer> {
    // Output is written in blocks of about this size (whole lines).
    private static final int BLOCK = 1 << 16;
    // Captures are decoded and formatted in blocks on this many threads at most (CaptureBlocks).
    private static final int WORKERS = Math.min(4, Runtime.getRuntime().availableProcessors());

    @Parameters(arity = "1..*", paramLabel = "CAPTURE", description = "capture file(s) or JSON Lines dumps")
    List<Path> inputs;

    @Option(
            names = "--format",
            paramLabel = "json|hex",
            defaultValue = "json",
            description = "json (JSON Lines, docs/DUMP_FORMAT.md; default) or hex (TinyOS Listen's lines)")
    String format;

    @Spec
    CommandSpec spec;

    /** A write to standard output failed; told apart from the input's IOExceptions, on any path. */
    private static final class WriteFailure extends RuntimeException {
        WriteFailure(IOException cause) {
            super(cause);
        }

        @Override
        public synchronized IOException getCause() {
            return (IOException) super.getCause();
        }
    }

    /** Standard output whose failed writes are {@link WriteFailure}s. */
    private static final class Output extends FilterOutputStream {
        Output(OutputStream out) {
            super(out);
        }

        @Override
        public void write(int b) {
            write(new byte[] {(byte) b}, 0, 1);
        }

        @Override
        public void write(byte[] b, int off, int len) {
            try {
                out.write(b, off, len);
            } catch (IOException e) {
                throw new WriteFailure(e);
            }
        }

        @Override
        public void flush() {
            try {
                out.flush();
            } catch (IOException e) {
                throw new WriteFailure(e);
            }
        }
    }

    @Override
    public Integer call() throws IOException {
        return run(spec.commandLine().getOut(), spec.commandLine().getErr());
    }

    /**
     * {@code decode [--format json|hex] CAPTURE...} run without picocli: its model is built by
     * reflection (about 0.3 s of CPU, longer than a 25 MB capture takes to decode). The same checks,
     * messages and exit codes as through picocli. Any other form (help, other options, no file)
     * returns null and goes through picocli like every command.
     */
    public static Integer runPlain(String[] args, PrintWriter out, PrintWriter err) {
        DecodeCommand c = new DecodeCommand();
        c.format = "json";
        c.inputs = new ArrayList<>();
        for (int i = 1; i < args.length; i++) {
            String a = args[i];
            if (a.equals("--format") && i + 1 < args.length && isFormat(args[i + 1])) {
                c.format = args[++i];
            } else if (a.startsWith("--format=") && isFormat(a.substring(9))) {
                c.format = a.substring(9);
            } else if (a.startsWith("-") || a.isEmpty()) {
                return null;
            } else {
                try {
                    c.inputs.add(Path.of(a));
                } catch (InvalidPathException e) {
                    return null;
                }
            }
        }
        if (c.inputs.isEmpty()) {
            return null;
        }
        try {
            return c.run(out, err);
        } catch (Exception e) {
            return Cli.report(err, "decode", e);
        }
    }

    private static boolean isFormat(String f) {
        return f.equals("json") || f.equals("hex");
    }

    Integer run(PrintWriter out, PrintWriter stderr) throws IOException {
        CaptureBlocks.Format lines = switch (format) {
            case "json" -> DumpFormat.LINES;
            case "hex" -> ListenFormat.LINES;
            default -> throw new Cli.UserException("--format: expected json or hex, not '" + format + "'");
        };
        InputFile.checkAll(inputs);
        // PrintStream and PrintWriter swallow write errors: write to the stream itself and check every write
        OutputStream stdout = new Output(Cli.stdout(out));
        AsciiBuffer b = new AsciiBuffer(BLOCK + 4096);
        long packets = 0;
        long bad = 0;
        long malformed = 0;
        long raw = 0;
        Map<String, Long> reasons = new TreeMap<>();
        List<RecordingGap> gaps = new ArrayList<>();
        DecoderCounters frames = DecoderCounters.ZERO;
        int workers = CaptureBlocks.workersFor(WORKERS);
        try {
            for (Path in : inputs) {
                PacketInput.Summary s;
                try {
                    if (workers > 1 && PacketInput.isCapture(in)) {
                        s = CaptureBlocks.decode(in, workers, lines, stdout);
                    } else {
                        s = PacketInput.read(
                                in,
                                p -> {
                                    lines.packet(b, p);
                                    writeFull(b, stdout);
                                },
                                f -> {
                                    lines.raw(b, f);
                                    writeFull(b, stdout);
                                },
                                n -> {});
                    }
                } catch (PacketInput.InputException e) {
                    flush(b, stdout);
                    throw new Cli.UserException(e.getMessage());
                }
                packets += s.packets();
                bad += s.badLines();
                malformed += s.malformedMessages();
                raw += s.rawFrames();
                for (Map.Entry<String, Long> e : s.badLineReasons().entrySet()) { // loops, not lambdas: start-up
                    reasons.merge(e.getKey(), e.getValue(), Long::sum);
                }
                frames = frames.plus(s.frames());
                for (RecordingGap gap : s.gaps()) {
                    gaps.add(gap);
                    stderr.println("decode: " + in + ": recording gap: " + gap.describe());
                }
                if (s.packets() == 0 && s.rawFrames() == 0) {
                    flush(b, stdout);
                    stderr.println(countersJson(frames, packets, malformed, bad, reasons, gaps, raw));
                    throw new Cli.UserException(PacketInput.notOurs(in, s));
                }
            }
            flush(b, stdout);
        } catch (WriteFailure e) {
            return writeFailed(e.getCause(), out, stderr);
        }
        stderr.println(countersJson(frames, packets, malformed, bad, reasons, gaps, raw));
        return 0;
    }

    /** Writes the buffer out once it holds a block. */
    private static void writeFull(AsciiBuffer b, OutputStream out) {
        if (b.size() >= BLOCK) {
            flush(b, out);
        }
    }

    private static void flush(AsciiBuffer b, OutputStream out) {
        try {
            b.writeTo(out);
            out.flush();
        } catch (IOException e) {
            throw new WriteFailure(e);
        }
    }

    /** One line naming the output and a non-zero exit; a closed pipe ({@code | head}) ends quietly. */
    private static int writeFailed(IOException e, PrintWriter out, PrintWriter stderr) {
        if (Cli.isBrokenPipe(e)) {
            return Cli.EXIT_PIPE_CLOSED;
        }
        String why = e.getMessage() == null ? e.getClass().getSimpleName() : e.getMessage();
        stderr.println("decode: cannot write to " + Cli.stdoutName(out) + ": " + why + " (the output is incomplete)");
        return Cli.EXIT_WRITE_FAILED;
    }

    static String countersJson(
            DecoderCounters c,
            long packets,
            long malformed,
            long bad,
            Map<String, Long> reasons,
            List<RecordingGap> gaps,
            long raw) {
        StringBuilder r = new StringBuilder("{");
        for (Map.Entry<String, Long> e : reasons.entrySet()) {
            r.append(r.length() > 1 ? "," : "")
                    .append('"')
                    .append(e.getKey())
                    .append("\":")
                    .append(e.getValue());
        }
        r.append('}');
        long gapPackets = 0;
        long gapBytes = 0;
        for (RecordingGap x : gaps) {
            gapPackets += Math.max(0, x.packets());
            gapBytes += x.bytes();
        }
        return "{\"bytes\":" + c.bytes() + ",\"frames\":" + c.frames() + ",\"packets\":" + packets
                + ",\"crcErrors\":" + c.crcErrors() + ",\"oversize\":" + c.oversize()
                + ",\"unknownProtocol\":" + c.unknownProtocol() + ",\"malformedFrames\":" + c.malformed()
                + ",\"shortFrames\":" + c.shortFrames() + ",\"noiseBytes\":" + c.noiseBytes()
                + ",\"malformedMessages\":" + malformed + ",\"badDumpLines\":" + bad
                + ",\"badDumpLineReasons\":" + r + ",\"recordingGaps\":" + gaps.size()
                + ",\"gapPackets\":" + gapPackets + ",\"gapBytes\":" + gapBytes + ",\"rawFrames\":" + raw + "}";
    }
}
