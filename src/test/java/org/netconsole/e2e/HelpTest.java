package org.netconsole.e2e;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Supplier;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.netconsole.app.Main;
import org.netconsole.link.cli.Cli;
import org.netconsole.listener.ListenerMain;
import picocli.CommandLine;

/** {@code --help} of both jars: every subcommand summarised in one whole sentence (issue 15 section 5). */
class HelpTest {

    static Supplier<CommandLine> jar(String name) {
        return name.equals("netconsole") ? Main::commandLine : () -> Cli.newCommandLine(new ListenerMain());
    }

    /** Each subcommand's summary (its header, else its first description line), recursively. */
    static List<String> summaries(CommandLine cl) {
        List<String> s = new ArrayList<>();
        for (CommandLine sub : cl.getSubcommands().values()) {
            CommandLine.Model.UsageMessageSpec u = sub.getCommandSpec().usageMessage();
            String[] lines = u.header().length > 0 ? u.header() : u.description();
            s.add(lines.length == 0 ? "" : lines[0]);
            s.addAll(summaries(sub));
        }
        return s;
    }

    @ParameterizedTest
    @ValueSource(strings = {"netconsole", "listener"})
    void everySummaryIsOneWholeSentenceAndTheHelpShowsItWhole(String name) {
        List<String> s = summaries(jar(name).get());
        assertThat(s).hasSizeGreaterThanOrEqualTo(5);
        assertThat(s).allSatisfy(line -> assertThat(line).endsWith(".").doesNotEndWith(",."));
        StringWriter w = new StringWriter();
        CommandLine cl = jar(name).get();
        cl.setOut(new PrintWriter(w));
        assertThat(cl.execute("--help")).isZero();
        String help = w.toString().replaceAll("\\s+", " ");
        for (CommandLine sub : cl.getSubcommands().values()) {
            if (!sub.getCommandName().equals("help")) {
                assertThat(help)
                        .contains(sub.getCommandSpec()
                                .usageMessage()
                                .description()[0]
                                .replaceAll("\\s+", " "));
            }
        }
    }
}
