package org.netconsole.listener.cli;

import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import org.netconsole.link.cli.Cli;
import org.netconsole.link.cli.types.InputFile;
import org.netconsole.link.dump.PacketInput;
import org.netconsole.link.heard.DumpTracker;
import org.netconsole.link.heard.StatsFormat;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** `listener stats INPUT`: the per-session dump statistics of a listener recording. */
@Command(
        name = "stats",
        mixinStandardHelpOptions = true,
        description = "Per NavMote session: lines offered, acknowledged, retransmitted, and by which NetMote,"
                + " from a listener capture or JSON Lines dump.")
public final class StatsCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(paramLabel = "INPUT", description = "the listener's capture or dump")
    Path input;

    @Option(names = "--json", description = "print one JSON object")
    boolean json;

    @Option(
            names = "--lines",
            description = "print one CSV row per line heard instead: navmote,session,lineSeq,"
                    + "tick,kind,transmissions,sentTo,ackedBy (NetMotes separated by ';', lineSeq unwrapped)")
    boolean lines;

    @Override
    public Integer call() throws Exception {
        InputFile.checkAll(List.of(input));
        DumpTracker t = new DumpTracker();
        PacketInput.Summary s;
        try {
            s = PacketInput.read(input, t);
            if (s.packets() == 0) {
                throw new Cli.UserException(PacketInput.notOurs(input, s));
            }
        } catch (PacketInput.InputException e) {
            throw new Cli.UserException(e.getMessage());
        }
        var err = spec.commandLine().getErr();
        if (s.badLines() > 0) {
            err.println("stats: " + input + ": " + s.badLines() + " dump lines rejected " + s.badLineReasons());
        }
        for (org.netconsole.link.record.RecordingGap gap : s.gaps()) {
            err.println("stats: " + input + ": RECORDING GAP: " + gap.describe()
                    + "; what the listener heard then is not in the recording");
        }
        err.flush();
        if (lines) {
            StatsFormat.linesCsv(t, spec.commandLine().getOut());
        } else {
            spec.commandLine()
                    .getOut()
                    .print(json ? StatsFormat.json(t, s.gaps()) + System.lineSeparator() : StatsFormat.text(t));
        }
        spec.commandLine().getOut().flush();
        return 0;
    }
}
