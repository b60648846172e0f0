package org.netconsole.app;

import java.io.PrintWriter;
import org.netconsole.app.cli.DecodeCommand;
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
        if (quickCompilationFor(args)) {
            ProcessWarmUp.startInBackground();
            QuickCompilation.requestInBackground();
        }
        Main.main(args);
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

    /** The decode's classes initialised on the other core while this one reads the arguments (not a lambda either). */
    private static final class DecodeClasses implements Runnable {
        @Override
        public void run() {
            try {
                CaptureBlocks.initialiseClasses();
            } catch (Throwable e) { // no stack trace from here: the main thread meets the same failure and says it
            }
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
