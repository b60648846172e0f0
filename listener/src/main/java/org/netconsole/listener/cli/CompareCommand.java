package org.netconsole.listener.cli;

import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import org.netconsole.link.cli.types.InputFile;
import org.netconsole.link.compare.Compare;
import org.netconsole.link.compare.CompareReport;
import org.netconsole.link.compare.ReportJson;
import org.netconsole.link.compare.ReportText;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** `listener compare LISTENER_INPUT RELAY_INPUT [--json]`: what the NavMote downloaded against what reached the RelayMote. */
@Command(
        name = "compare",
        mixinStandardHelpOptions = true,
        description = {
            "Compares what the NavMote downloaded (the listener's recording) with what reached the"
                    + " RelayMote, per (navmote, session): missing lines, duplicates, mismatched bytes, and where"
                    + " the missing lines were stored.",
            "Each input is a raw capture or a JSON Lines dump. Definitions: docs/LISTENER.md."
        },
        exitCodeListHeading = "%nExit status:%n",
        exitCodeList = {"0:nothing missing", "1:lines missing", "2:bad input"})
public final class CompareCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "LISTENER_INPUT", description = "the listener's capture or dump")
    Path listenerInput;

    @Parameters(index = "1", paramLabel = "RELAY_INPUT", description = "the RelayMote's capture or dump")
    Path relayInput;

    @Option(names = "--json", description = "print one JSON object instead of the text report")
    boolean json;

    @Override
    public Integer call() throws Exception {
        InputFile.checkAll(List.of(listenerInput, relayInput));
        CompareReport r = Compare.standard().run(listenerInput, relayInput);
        var out = spec.commandLine().getOut();
        if (json) {
            out.println(ReportJson.toJson(r));
        } else {
            out.print(ReportText.format(r));
        }
        out.flush();
        return r.anyMissing() ? 1 : 0;
    }
}
