package org.netconsole.app.cli;

import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.Executor;
import org.netconsole.core.dr.DeadReckoning;
import org.netconsole.core.dr.DrParameters;
import org.netconsole.core.dr.PreparedSession;
import org.netconsole.core.dr.SessionResult;
import org.netconsole.core.reassembly.SessionLines;

/**
 * {@code process CAPTURE... --out DIR}, the usual run, spends its first half second in the JVM's start and in picocli
 * building the command's model before a byte is read. This reads, prepares and reconstructs the inputs with the
 * default knobs on another thread from the jar's entry on, while the main thread parses the command line; the command
 * takes the result only for the same inputs and knobs it would have used itself ({@link #loaded}, {@link #prepared},
 * {@link #result}: equal {@link DrParameters}), and does the work itself otherwise, or when this failed in any way. The
 * stages are pure functions of the files' bytes and the knobs, so the output is the same either way.
 *
 * <p>Only the plain form is taken ahead: {@code process}, then paths of regular files and {@code --out DIR}; any other
 * option (knobs, {@code --report}, {@code --session}, an {@code @file}) leaves it to the command. Not on one core (there
 * it would only take turns with the main thread), and not when stderr is a terminal and the inputs are large enough for
 * the progress bar the command's own reading draws there.
 */
public final class ProcessPrefetch {
    private final List<Path> inputs;
    private final DrParameters params = DrParameters.defaults();
    private final CompletableFuture<Done> done = new CompletableFuture<>();
    private volatile boolean taken;
    // the command's knobs as compared by expect (the main thread's only): a record's first equals links its
    // ObjectMethods call site for milliseconds, which after the wait would be on the run's critical path
    private DrParameters expected;
    private boolean sameDetector;
    private boolean sameParams;

    /** What the thread computed: the inputs read and, per session in order, the prepared session and its result. */
    private record Done(DrInputs.Loaded loaded, List<PreparedSession> prepared, List<SessionResult> results) {}

    private ProcessPrefetch(List<Path> inputs) {
        this.inputs = inputs;
    }

    /** Starts the work for {@code args} (the jar's arguments) on a daemon thread; null when it does not apply. */
    public static ProcessPrefetch start(String[] args) {
        if (Runtime.getRuntime().availableProcessors() < 2) {
            return null;
        }
        List<Path> inputs = plainInputs(args);
        if (inputs == null) {
            return null;
        }
        long bytes = 0;
        for (Path p : inputs) {
            try {
                bytes += Files.size(p);
            } catch (java.io.IOException e) {
                return null; // the command says what is wrong with it
            }
        }
        if (bytes > DrInputs.PROGRESS_BYTES && Terminal.stderrIsTerminal()) {
            return null;
        }
        return begin(inputs);
    }

    /** Starts the work for {@code inputs} on a daemon thread, whatever the machine. */
    static ProcessPrefetch begin(List<Path> inputs) {
        ProcessPrefetch p = new ProcessPrefetch(List.copyOf(inputs));
        // not a lambda: the JVM's first lambda costs tens of ms to link, which this thread pays instead of main
        Thread t = new Thread(
                new Runnable() {
                    @Override
                    public void run() {
                        p.compute();
                    }
                },
                "process-prefetch");
        t.setDaemon(true);
        t.start();
        return p;
    }

    /**
     * The inputs of {@code process PATH... [--out DIR | --out=DIR] PATH...} when each is a regular file; null for any
     * other form.
     */
    static List<Path> plainInputs(String[] args) {
        if (args.length < 2 || !args[0].equals("process")) {
            return null;
        }
        List<Path> inputs = new ArrayList<>();
        boolean out = false;
        for (int i = 1; i < args.length; i++) {
            String a = args[i];
            if (a.equals("--out") && !out && i + 1 < args.length) {
                out = true;
                i++;
            } else if (a.startsWith("--out=") && !out) {
                out = true;
            } else if (a.isEmpty() || a.startsWith("-") || a.startsWith("@")) {
                return null;
            } else {
                try {
                    Path p = Path.of(a);
                    if (!Files.isRegularFile(p)) {
                        return null;
                    }
                    inputs.add(p);
                } catch (InvalidPathException e) {
                    return null;
                }
            }
        }
        return out && !inputs.isEmpty() ? List.copyOf(inputs) : null;
    }

    private void compute() {
        try {
            DrInputs.Loaded loaded = DrInputs.load(inputs, null);
            List<PreparedSession> prepared = new ArrayList<>();
            List<SessionResult> results = new ArrayList<>();
            for (SessionLines sl : loaded.sessions()) {
                // the calibration beside the step table: the second core is free by now
                SessionResult r = DeadReckoning.prepareAndReconstruct(sl, params, BESIDE);
                prepared.add(r.session());
                results.add(r);
            }
            done.complete(new Done(loaded, prepared, results));
        } catch (Throwable e) { // bad input, a small heap: the command does it itself and says what is wrong
            done.complete(null);
        }
    }

    /** Runs each task on a daemon thread of its own (one a session). Not a lambda: see {@link #begin}. */
    static final Executor BESIDE = new Executor() {
        @Override
        public void execute(Runnable r) {
            Thread t = new Thread(r, "process-calibration");
            t.setDaemon(true);
            t.start();
        }
    };

    /** Waits for the thread (through interrupts, which are kept); null when it failed. */
    private Done await() {
        boolean interrupted = false;
        try {
            while (true) {
                try {
                    return done.get();
                } catch (InterruptedException e) {
                    interrupted = true;
                } catch (ExecutionException e) {
                    return null; // compute completes normally, even on failure
                }
            }
        } finally {
            if (interrupted) {
                Thread.currentThread().interrupt();
            }
        }
    }

    /** Compares {@code p}, the knobs {@link #prepared} and {@link #result} will be asked for, with these: before the wait. */
    void expect(DrParameters p) {
        sameDetector = p == params || sameDetector(p);
        sameParams = p == params || p.equals(params);
        expected = p;
    }

    /**
     * The knobs this works with: {@link DrParameters#defaults()}, those of {@code process} without options, as this
     * very object, so that {@link #expect} need not compare them (the records' first {@code equals} links their
     * ObjectMethods call sites: 60 ms of CPU while this thread reads the capture).
     */
    DrParameters params() {
        return params;
    }

    private boolean sameDetector(DrParameters p) {
        return p.detector().equals(params.detector()) && Double.compare(p.k(), params.k()) == 0;
    }

    /** The inputs as {@link DrInputs#load} reads them without a tap or a progress bar; null when not these. */
    DrInputs.Loaded loaded(List<Path> paths) {
        if (!inputs.equals(paths)) {
            await(); // not ours: let it end, so that two readings never hold the heap at once
            return null;
        }
        Done d = await();
        taken = d != null;
        return d == null ? null : d.loaded();
    }

    /** Hands {@code p} to {@code command} when it is a {@code process} command (the jar's entry: {@code Main}). */
    public static void handTo(Object command, ProcessPrefetch p) {
        if (command instanceof ProcessCommand c) {
            c.prefetch = p;
        }
    }

    /** Session {@code i} prepared as {@code process} prepares it: taken from {@code pre} (null: none) when it can be. */
    static PreparedSession prepare(ProcessPrefetch pre, int i, SessionLines sl, DrParameters p) {
        PreparedSession s = pre == null ? null : pre.prepared(i, p);
        return s != null ? s : DeadReckoning.prepare(sl, p.detector(), p.k());
    }

    /** {@code s} (session {@code i}) reconstructed with {@code p}: taken from {@code pre} (null: none) when it can be. */
    static SessionResult reconstruct(ProcessPrefetch pre, int i, PreparedSession s, DrParameters p) {
        SessionResult r = pre == null ? null : pre.result(i, p);
        return r != null && r.session() == s ? r : DeadReckoning.reconstruct(s, p);
    }

    /** Whether a command took the inputs read here (for tests). */
    boolean taken() {
        return taken;
    }

    /**
     * Session {@code i} of {@link #loaded} as {@link DeadReckoning#prepare} makes it with {@code p}'s detector and K;
     * null for other knobs.
     */
    PreparedSession prepared(int i, DrParameters p) {
        Done d = await();
        return d != null && (p == expected ? sameDetector : sameDetector(p))
                ? d.prepared().get(i)
                : null;
    }

    /** Session {@code i} of {@link #loaded} as {@link DeadReckoning#reconstruct} makes it with {@code p}; null for other knobs. */
    SessionResult result(int i, DrParameters p) {
        Done d = await();
        return d != null && (p == expected ? sameParams : p.equals(params))
                ? d.results().get(i)
                : null;
    }
}
