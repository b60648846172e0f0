package org.netconsole.app.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * Whether the process's stderr is a terminal: a progress bar redrawn with carriage returns is for a
 * person watching, and would litter a log file or a pipe with hundreds of partial lines.
 */
final class Terminal {
    private static final Path STDERR_FD = Path.of("/proc/self/fd/2");

    private Terminal() {}

    /** {@code err} when stderr is a terminal, else null (no progress bar). */
    static PrintWriter progressTo(PrintWriter err) {
        return stderrIsTerminal() ? err : null;
    }

    static boolean stderrIsTerminal() {
        if (Files.isSymbolicLink(STDERR_FD)) {
            try {
                return isTerminalDevice(Files.readSymbolicLink(STDERR_FD).toString());
            } catch (IOException | UnsupportedOperationException e) {
                return false;
            }
        }
        // no /proc (macOS, Windows): the JDK's console needs stdin and stdout on a terminal, close enough
        return System.console() != null;
    }

    /** A Linux terminal device (pseudo-terminal, virtual console, serial console) as /proc names fd 2's target. */
    static boolean isTerminalDevice(String target) {
        return target.startsWith("/dev/pts/") || target.startsWith("/dev/tty") || target.equals("/dev/console");
    }
}
