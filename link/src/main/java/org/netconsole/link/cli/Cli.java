package org.netconsole.link.cli;

import java.io.FileDescriptor;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.io.OutputStreamWriter;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import org.netconsole.link.cli.types.Numbers;
import picocli.CommandLine;
import picocli.CommandLine.Model.ArgSpec;
import picocli.CommandLine.Model.OptionSpec;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.TypeConversionException;
import picocli.CommandLine.UnmatchedArgumentException;

/**
 * Common picocli set-up: bad input is one line on stderr and a non-zero exit, never a stack trace.
 * The exit codes are the table in the README ("Exit status").
 */
public final class Cli {
    private Cli() {}

    /** Exit code for a finding the command reports (compare: lines missing) or a link that cannot be opened. */
    public static final int EXIT_FINDING = 1;
    /** Exit code for bad input (usage errors, unreadable or foreign files). */
    public static final int EXIT_BAD_INPUT = 2;
    /** Exit code when an output or a recording could not be written completely (a full disk, an I/O error). */
    public static final int EXIT_WRITE_FAILED = 3;
    /** Exit code when the heap was too small for the input. */
    public static final int EXIT_NO_MEMORY = 4;
    /** Exit code when the reader of standard output went away ({@code | head}): 128 + SIGPIPE, as a shell shows it. */
    public static final int EXIT_PIPE_CLOSED = 141;

    public static CommandLine newCommandLine(Object command) {
        return configure(new CommandLine(command));
    }

    /** Sets the converters and the error handling on a command line and the subcommands it has now. */
    public static CommandLine configure(CommandLine cl) {
        // picocli's own double converter takes NaN and reads 1e309 as Infinity; no knob is meant to be either
        cl.registerConverter(Double.class, new Numbers.Finite());
        cl.registerConverter(double.class, new Numbers.Finite());
        cl.setExecutionExceptionHandler(
                (ex, commandLine, parseResult) -> report(commandLine.getErr(), commandLine.getCommandName(), ex));
        cl.setParameterExceptionHandler((ex, args) -> {
            CommandLine c = ex.getCommandLine();
            c.getErr().println(c.getCommandName() + ": " + oneLine(ex));
            return EXIT_BAD_INPUT;
        });
        return cl;
    }

    /**
     * The one line for a command that failed, and its exit code (the same with or without picocli): a
     * {@link UserException}'s own code; anything else, the domain's {@link org.netconsole.link.BadInputException}
     * included, is bad input.
     */
    public static int report(PrintWriter err, String command, Exception ex) {
        String msg = ex.getMessage() == null ? ex.getClass().getSimpleName() : ex.getMessage();
        err.println(command + ": " + msg);
        err.flush();
        return ex instanceof UserException ue ? ue.exitCode() : EXIT_BAD_INPUT;
    }

    /**
     * A bad option value as "--option: why" (the converter's message names the value); other usage
     * errors (unknown or missing options) with a pointer to the command's help, on the same line.
     */
    static String oneLine(ParameterException ex) {
        if (ex.getCause() instanceof TypeConversionException tce && tce.getMessage() != null) {
            ArgSpec a = ex.getArgSpec();
            // a positional's converter names the value itself (a file: "capture.uart: no such file")
            return a instanceof OptionSpec o ? o.longestName() + ": " + tce.getMessage() : tce.getMessage();
        }
        String hint = ex instanceof UnmatchedArgumentException u
                        && !u.getSuggestions().isEmpty()
                ? "did you mean " + String.join(" or ", u.getSuggestions()) + "? "
                : "";
        return ex.getMessage() + " (" + hint + "see '"
                + ex.getCommandLine().getCommandSpec().qualifiedName() + " --help')";
    }

    /** A program's arguments run against standard output and error; returns the exit code. */
    @FunctionalInterface
    public interface Program {
        int run(String[] args, PrintWriter out, PrintWriter err);
    }

    /** {@link #runMain(String, Program, String...)} for a command line. */
    public static int runMain(String program, CommandLine cl, String... args) {
        return runMain(program, (a, out, err) -> cl.setOut(out).setErr(err).execute(a), args);
    }

    /**
     * Runs {@code args} as the process's main: standard output is the process's own (so commands can
     * check their writes, {@link #stdout}), and an OutOfMemoryError on any thread ends the process with
     * one line and {@link #EXIT_NO_MEMORY}, never a stack trace. Returns the exit code.
     */
    public static int runMain(String program, Program run, String... args) {
        String command = args.length > 0 && !args[0].startsWith("-") ? program + " " + args[0] : program;
        String rest =
                String.join(" ", java.util.Arrays.asList(args).subList(command.equals(program) ? 0 : 1, args.length));
        // Not a lambda: its bootstrap is start-up time of every command (decode's is a third of a second).
        Thread.setDefaultUncaughtExceptionHandler(new Thread.UncaughtExceptionHandler() {
            @Override
            public void uncaughtException(Thread t, Throwable e) {
                if (e instanceof OutOfMemoryError) {
                    System.exit(outOfMemory(program, command, rest)); // a half-done job must not go on
                }
                System.err.print("Exception in thread \"" + t.getName() + "\" ");
                e.printStackTrace();
            }
        });
        Stdout out = new Stdout();
        PrintWriter err =
                new PrintWriter(new OutputStreamWriter(System.err, java.nio.charset.Charset.defaultCharset()), true);
        try {
            int code = run.run(args, out, err);
            out.flush();
            err.flush();
            return code;
        } catch (OutOfMemoryError e) {
            return outOfMemory(program, command, rest);
        }
    }

    /**
     * Prints the one line for an OutOfMemoryError and returns the exit code, e.g. "netconsole process:
     * not enough memory for day1.uart --out out (heap limit 96 MB); try java -Xmx256m -jar netconsole.jar process ...".
     */
    static int outOfMemory(String program, String command, String args) {
        long maxMb = Runtime.getRuntime().maxMemory() >> 20;
        long suggest = Math.max(256, Long.highestOneBit(Math.max(1, maxMb)) * 4);
        String what = args.isEmpty() ? "this" : args.length() > 100 ? args.substring(0, 97) + "..." : args;
        System.err.println(String.format(
                Locale.ROOT,
                "%s: not enough memory for %s (heap limit %d MB); try java" + " -Xmx%dm -jar %s.jar%s ...",
                command,
                what,
                maxMb,
                suggest,
                program,
                command.equals(program) ? "" : command.substring(program.length())));
        System.err.flush();
        return EXIT_NO_MEMORY;
    }

    /**
     * Standard output for a command that must know whether its writes arrived: the process's
     * stdout itself (unbuffered; wrap it) when the command line writes there, else the command line's
     * writer (tests), whose swallowed errors are turned back into an IOException. {@code w} is a
     * command line's {@code getOut()} or the writer {@link #runMain} hands a {@link Program}.
     */
    public static OutputStream stdout(PrintWriter w) {
        w.flush();
        if (w instanceof Stdout s) {
            return s.raw;
        }
        return new OutputStream() {
            private final java.nio.charset.CharsetDecoder utf8 = StandardCharsets.UTF_8.newDecoder();
            private final java.nio.ByteBuffer pending = java.nio.ByteBuffer.allocate(1 << 16);
            private final java.nio.CharBuffer chars = java.nio.CharBuffer.allocate(1 << 16);

            @Override
            public void write(int b) throws IOException {
                write(new byte[] {(byte) b}, 0, 1);
            }

            @Override
            public void write(byte[] b, int off, int len) throws IOException {
                while (len > 0) {
                    int n = Math.min(len, pending.remaining());
                    pending.put(b, off, n);
                    off += n;
                    len -= n;
                    pending.flip();
                    utf8.decode(pending, chars, false);
                    pending.compact();
                    chars.flip();
                    w.append(chars);
                    chars.clear();
                }
                check();
            }

            @Override
            public void flush() throws IOException {
                w.flush();
                check();
            }

            private void check() throws IOException {
                if (w.checkError()) {
                    throw new IOException("write error");
                }
            }
        };
    }

    /** What standard output is, for a message: its file ("/dev/full", "out/packets.jsonl") or "standard output". */
    public static String stdoutName(PrintWriter out) {
        if (!(out instanceof Stdout)) {
            return "standard output";
        }
        try {
            Path target = Files.readSymbolicLink(Path.of("/proc/self/fd/1"));
            return target.isAbsolute() && !target.toString().startsWith("/proc/")
                    ? target.toString()
                    : "standard output";
        } catch (IOException | UnsupportedOperationException | SecurityException e) {
            return "standard output";
        }
    }

    /** Whether a write failed because the reading end of a pipe was closed ({@code | head}). */
    public static boolean isBrokenPipe(IOException e) {
        String m = e.getMessage();
        return m != null && (m.contains("Broken pipe") || m.contains("pipe is being closed") || m.contains("EPIPE"));
    }

    /** The process's stdout as a writer, keeping the raw stream for commands that check their writes. */
    private static final class Stdout extends PrintWriter {
        final OutputStream raw;

        Stdout() {
            this(new FileOutputStream(FileDescriptor.out));
        }

        private Stdout(OutputStream raw) {
            super(new OutputStreamWriter(raw, java.nio.charset.Charset.defaultCharset()), true);
            this.raw = raw;
        }
    }

    /** An error the user caused; its message is the whole story, shown as one line. */
    public static class UserException extends RuntimeException {
        private final int exitCode;

        public UserException(String message) {
            this(message, EXIT_BAD_INPUT);
        }

        public UserException(String message, int exitCode) {
            super(message);
            this.exitCode = exitCode;
        }

        public int exitCode() {
            return exitCode;
        }
    }
}
