package org.netconsole.app;

import java.io.PrintWriter;
import org.netconsole.app.cli.DecodeCommand;
import org.netconsole.app.cli.ProcessPrefetch;
import org.netconsole.app.cli.ProcessWarmUp;
import org.netconsole.link.cli.Cli;
import org.netconsole.link.dump.CaptureBlocks;

/**
 * The jar's entry point: plain {@code decode FILE...} runs without picocli or the command classes
 * being loaded ({@link DecodeCommand#runPlain}; a 25 MB capture decodes in about the time the JVM
 * takes to load picocli and build its model), anything else is {@link Main#main}.
 */
public final class Launcher {
    private Launcher() {}

    public static void main(String[] args) {
        if (args.length > 0 && args[0].equals("decode")) {
            Thread classes = new Thread(new DecodeClasses(), "decode-classes");
            classes.setDaemon(true);
            classes.start();
            System.exit(Cli.runMain("netconsole", new PlainDecode(), args));
        }
        ProcessPrefetch prefetch = null;
        if (quickCompilationFor(args)) {
            QuickCompilation.requestInBackground(); // first: every compile after it is C1's quick one
            prefetch = ProcessPrefetch.start(args);
            ProcessWarmUp.startInBackground(); // measured: the prefetch runs later stages sooner with it
        }
        Main.main(args, prefetch);
    }

    /**
     * {@code process} is a batch run of seconds: C1 alone finishes it sooner ({@link QuickCompilation}), and its code
     * is best loaded and warmed on the second core while the main thread reads the capture ({@link ProcessWarmUp}). The GUI,
     * the gateway and the accuracy runs live long enough for C2 to pay. Asked here, at the jar's entry, not in the
     * process command: the directive holds for the whole JVM, and tests and the GUI run process inside theirs.
     */
    static boolean quickCompilationFor(String[] args) {
        return args.length > 0 && args[0].equals("process");
    }

    /**
     * What C2 does not inline into decode's hot methods: the number, pair and hex writers, the frame decoder's
     * unescaping, delivery and packet parsing, the two CRCs, the packet view's setter, a payload's fields and their
     * check; each is compiled once on its own instead. Inlined, they make C2's compiles of the few hot methods
     * several times larger, and in a run of well under a second that compile time (on the second core, beside the
     * workers) costs more than the calls: measured, about a fifth of decode's CPU (docs/PERFORMANCE.md, branch
     * speed14), like {@code -XX:InlineSmallCode=500}, which a jar cannot pass.
     */
    static final String DECODE_DIRECTIVE = "[{ match: \"org/netconsole/*.*\", inline: ["
            + dontInline("org/netconsole/core/text/AsciiBytes.append(J)Lorg/netconsole/core/text/AsciiBytes;")
            + dontInline("org/netconsole/core/text/AsciiBytes.append(I)Lorg/netconsole/core/text/AsciiBytes;")
            + dontInline("org/netconsole/link/dump/AsciiBuffer.appendPairs")
            + dontInline("org/netconsole/core/text/AsciiBytes.appendHex([BII)Lorg/netconsole/core/text/AsciiBytes;")
            + dontInline("org/netconsole/link/dump/DumpFormat.crc")
            + dontInline("org/netconsole/link/dump/DumpFormat.fields")
            + dontInline("org/netconsole/core/msg/MessageType.problem")
            + dontInline("org/netconsole/core/msg/Field.read")
            + dontInline("org/netconsole/core/wire/Crc16.of([BII)I")
            + dontInline("org/netconsole/core/wire/PacketView.set")
            + dontInline("org/netconsole/core/wire/FrameDecoder.unstuff")
            + dontInline("org/netconsole/core/wire/FrameDecoder.deliver")
            + "\"-org/netconsole/core/wire/FrameDecoder.packetFrame\"] }]";

    private static String dontInline(String method) {
        return "\"-" + method + "\", ";
    }

    /**
     * The decode's classes initialised on the other core while this one reads the arguments, then the decode's
     * compiler directive, before C2 compiles the hot methods (not a lambda either).
     */
    private static final class DecodeClasses implements Runnable {
        @Override
        public void run() {
            try {
                CaptureBlocks.initialiseClasses();
            } catch (Throwable e) { // no stack trace from here: the main thread meets the same failure and says it
            }
            CompilerDirectives.add(DECODE_DIRECTIVE);
        }
    }

    /** Not a lambda: its bootstrap would cost decode's start-up. */
    private static final class PlainDecode implements Cli.Program {
        @Override
        public int run(String[] args, PrintWriter out, PrintWriter err) {
            Integer rc = DecodeCommand.runPlain(args, out, err);
            return rc != null ? rc : Main.execute(args, out, err);
        }
    }
}
