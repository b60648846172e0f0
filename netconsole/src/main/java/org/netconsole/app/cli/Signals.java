package org.netconsole.app.cli;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;

/**
 * Ctrl-C (SIGINT) and SIGTERM for a command that stops cleanly by itself: the handler replaces the
 * JVM's (which would start the shutdown at once and exit with 130 / 143), so the command can close
 * its links, flush its files and return 0. The JVM's handlers come back with the returned actions.
 * Where the platform has no such signal (Windows: no TERM), that one is left alone.
 */
final class Signals {
    private Signals() {}

    /** Calls {@code onSignal} with "SIGINT" or "SIGTERM" on a signal thread; returns the actions that restore. */
    @SuppressWarnings("restriction")
    static List<Runnable> onInterrupt(Consumer<String> onSignal) {
        List<Runnable> restore = new ArrayList<>();
        for (String name : new String[] {"INT", "TERM"}) {
            try {
                sun.misc.Signal signal = new sun.misc.Signal(name);
                sun.misc.SignalHandler old = sun.misc.Signal.handle(signal, s -> onSignal.accept("SIG" + name));
                restore.add(() -> sun.misc.Signal.handle(signal, old));
            } catch (IllegalArgumentException | UnsupportedOperationException e) {
                // no such signal here, or the JVM keeps it (-Xrs): the shutdown hook still stops cleanly
            }
        }
        return restore;
    }
}
