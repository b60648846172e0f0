package org.netconsole.listener;

import java.io.PrintWriter;
import java.io.StringWriter;
import org.netconsole.link.cli.Cli;
import picocli.CommandLine;

/** Runs the `listener` command line in this JVM, as the jar would, and keeps what it printed. */
public final class ListenerCli {
    private ListenerCli() {}

    /** The exit status and everything printed to stdout and stderr. */
    public record Run(int exit, String out, String err) {}

    public static Run cli(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        CommandLine cl = Cli.newCommandLine(new ListenerMain());
        cl.setOut(new PrintWriter(out));
        cl.setErr(new PrintWriter(err));
        int exit = cl.execute(args);
        return new Run(exit, out.toString(), err.toString());
    }
}
