package org.netconsole.app.cli;

import java.io.PrintWriter;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.netconsole.link.cli.Cli;

/**
 * The plain {@code process CAPTURE... --out DIR} without picocli: building the command's model (its annotations, the
 * mixins, the converters) took 150-200 ms of CPU on the main thread while the prefetch read the capture on the same two
 * cores. The command runs with the values picocli would give it (its fields' defaults, the inputs and DIR as paths) and
 * fails as it does there: one line "process: why" and the exception's exit code. Any other form (an option, an
 * {@code @file}, a DIR picocli could read another way) is left to picocli.
 */
public final class PlainProcess {
    private PlainProcess() {}

    /** Runs {@code args} when they are the plain form and returns the exit code; null when picocli must. */
    public static Integer run(String[] args, PrintWriter out, PrintWriter err, ProcessPrefetch prefetch) {
        Path dir = outDir(args);
        List<Path> inputs = dir == null ? null : ProcessPrefetch.plainInputs(args);
        if (inputs == null) {
            return null;
        }
        ProcessCommand c = new ProcessCommand();
        c.inputs = new ArrayList<>(inputs);
        c.out = dir;
        c.dr = new DrOptions(); // no option given: the knobs are the defaults, the prefetch's own (PlainProcessTest)
        c.prefetch = prefetch;
        c.plainOut = out;
        c.plainErr = err;
        try {
            return c.call();
        } catch (Exception e) { // what picocli's handler (Cli.configure) prints and returns
            return Cli.report(err, "process", e);
        }
    }

    /**
     * DIR of the one {@code --out DIR} or {@code --out=DIR}; null when there is none, or when DIR is empty or starts
     * with '-' (picocli may take it for an option) or '@' (an argument file).
     */
    static Path outDir(String[] args) {
        String dir = null;
        for (int i = 1; i < args.length; i++) {
            String a = args[i];
            if (a.equals("--out") && i + 1 < args.length) {
                dir = args[++i];
            } else if (a.startsWith("--out=")) {
                dir = a.substring("--out=".length());
            } else {
                continue;
            }
            if (dir.isEmpty() || dir.startsWith("-") || dir.startsWith("@")) {
                return null;
            }
            break; // a second --out is not plain: plainInputs refuses it
        }
        try {
            return dir == null ? null : Path.of(dir);
        } catch (InvalidPathException e) {
            return null;
        }
    }
}
