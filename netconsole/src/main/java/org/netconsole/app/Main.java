package org.netconsole.app;

import java.io.PrintWriter;
import org.netconsole.app.cli.PlainProcess;
import org.netconsole.app.cli.ProcessPrefetch;
import org.netconsole.link.cli.Cli;
import picocli.CommandLine;
import picocli.CommandLine.Command;

/**
 * One jar for GUI and CLI (as JOSM does): with no subcommand the operator GUI opens,
 * otherwise the named headless tool runs.
 */
@Command(
        name = "netconsole",
        mixinStandardHelpOptions = true,
        version = "NetConsole 0.1.0",
        description = "NavMote dead-reckoning console: GUI (no arguments) and headless tools.",
        subcommands = {
            CommandLine.HelpCommand.class,
            org.netconsole.app.cli.DecodeCommand.class,
            org.netconsole.app.cli.ProcessCommand.class,
            org.netconsole.app.cli.CalibrateKCommand.class,
            org.netconsole.app.cli.CalibrateCompassCommand.class,
            org.netconsole.app.cli.AccuracyCommand.class,
            org.netconsole.app.gui.GuiCommand.class,
            org.netconsole.app.cli.GatewayCommand.class,
            org.netconsole.app.cli.SimulateCommand.class,
        })
public final class Main implements Runnable {

    public static void main(String[] args) {
        main(args, null);
    }

    /** As {@link #main}, with the work {@code process} may find done ahead (null: none). */
    static void main(String[] args, ProcessPrefetch prefetch) {
        System.exit(Cli.runMain("netconsole", new Execute(prefetch), args));
    }

    /** Not a lambda: the JVM's first lambda links for tens of ms on the main thread before a command starts. */
    private static final class Execute implements Cli.Program {
        private final ProcessPrefetch prefetch;

        Execute(ProcessPrefetch prefetch) {
            this.prefetch = prefetch;
        }

        @Override
        public int run(String[] args, PrintWriter out, PrintWriter err) {
            return execute(args, out, err, prefetch);
        }
    }

    /**
     * Runs {@code args} as {@link #main} does, against {@code out} and {@code err}: plain
     * {@code decode FILE...} and {@code process CAPTURE... --out DIR} without picocli
     * ({@link org.netconsole.app.cli.DecodeCommand#runPlain}, {@link PlainProcess}),
     * {@code NAME ...} with only that subcommand's model, anything else with the whole command line.
     * Returns the exit code; tests run it in process.
     */
    public static int execute(String[] args, PrintWriter out, PrintWriter err) {
        return execute(args, out, err, null);
    }

    /** As {@link #execute(String[], PrintWriter, PrintWriter)}; {@code prefetch} is handed to {@code process}. */
    public static int execute(String[] args, PrintWriter out, PrintWriter err, ProcessPrefetch prefetch) {
        if (args.length > 0 && args[0].equals("decode")) {
            Integer rc = org.netconsole.app.cli.DecodeCommand.runPlain(args, out, err);
            if (rc != null) {
                return rc;
            }
        }
        if (args.length > 0 && args[0].equals("process")) {
            Integer rc = PlainProcess.run(args, out, err, prefetch);
            if (rc != null) {
                return rc;
            }
        }
        CommandLine cl = args.length > 0 ? single(args[0], prefetch) : null;
        return (cl != null ? cl : commandLine()).setOut(out).setErr(err).execute(args);
    }

    /**
     * For {@code netconsole NAME ...}: a command line with only that subcommand, so start-up does
     * not build every command's model (a third of a second before `decode` reads a byte). Null
     * when NAME is not a subcommand.
     */
    static CommandLine single(String name, ProcessPrefetch prefetch) {
        for (Class<?> c : Main.class.getAnnotation(Command.class).subcommands()) {
            Command cmd = c.getAnnotation(Command.class);
            if (cmd != null && cmd.name().equals(name) && c != CommandLine.HelpCommand.class) {
                CommandLine cl = new CommandLine(new Root());
                try {
                    Object command = CommandLine.defaultFactory().create(c);
                    ProcessPrefetch.handTo(command, prefetch);
                    cl.addSubcommand(name, command);
                } catch (Exception e) {
                    return null;
                }
                return Cli.configure(cl);
            }
        }
        return null;
    }

    /** The root of {@link #single}: the same name, version and help as this one. */
    @Command(name = "netconsole", mixinStandardHelpOptions = true, version = "NetConsole 0.1.0")
    static final class Root implements Runnable {
        @Override
        public void run() {}
    }

    /** Runs the command line and returns the exit code, for tests. */
    public static int run(String... args) {
        return commandLine().execute(args);
    }

    /** The configured command line, so tests can redirect its output. */
    public static CommandLine commandLine() {
        return Cli.newCommandLine(new Main());
    }

    /** No subcommand: the operator GUI, as {@code netconsole gui}. */
    @Override
    public void run() {
        try {
            new org.netconsole.app.gui.GuiCommand().call();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
