package org.netconsole.listener;

import org.netconsole.app.Cli;
import picocli.CommandLine;
import picocli.CommandLine.Command;

/** The Listener: GUI with no arguments, otherwise the named headless tool. */
@Command(name = "listener", mixinStandardHelpOptions = true, version = "NetConsole Listener 0.1.0",
        description = "Sniffs the NavMote dump, compares it with what reached the RelayMote, controls NetMotes.",
        subcommands = {
                CommandLine.HelpCommand.class,
                org.netconsole.listener.cli.CaptureCommand.class,
                org.netconsole.listener.cli.StatsCommand.class,
                org.netconsole.listener.cli.CompareCommand.class,
                org.netconsole.listener.cli.ControlCommand.class,
        })
public final class ListenerMain implements Runnable {

    public static void main(String[] args) {
        System.exit(run(args));
    }

    public static int run(String... args) {
        return Cli.newCommandLine(new ListenerMain()).execute(args);
    }

    @Override
    public void run() {
        new CommandLine(this).usage(System.out);
    }
}
