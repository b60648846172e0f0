package org.netconsole.listener.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.netconsole.core.msg.Message;
import org.netconsole.core.source.ByteSource;
import org.netconsole.core.source.SourceStatus;
import org.netconsole.link.cli.Cli;
import org.netconsole.link.cli.types.Plural;
import org.netconsole.link.dump.PacketSummaries;
import org.netconsole.link.heard.DumpTracker;
import org.netconsole.link.heard.StatsFormat;
import org.netconsole.link.record.SessionRecorder;
import org.netconsole.listener.ListenerLink;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * `listener capture --source SPEC`: records what the sniffer hears (capture + JSON Lines, flushed per
 * packet), prints each packet, and at the end the per-session dump statistics. Ends on Ctrl-C, after
 * {@code --seconds}, or when a replayed file ends.
 */
@Command(
        name = "capture",
        mixinStandardHelpOptions = true,
        description = "Records the NavMote dump traffic the sniffer hears and prints the per-session statistics.",
        exitCodeListHeading = "%nExit status:%n",
        exitCodeList = {
            "0:recorded",
            "1:the source cannot be opened",
            "2:bad input",
            "3:the recording could not be written completely (holes marked in it)"
        })
public final class CaptureCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Mixin
    SourceOptions sourceOptions;

    @Option(
            names = "--out",
            defaultValue = "recordings",
            paramLabel = "DIR",
            description = "recordings go to DIR/<date-time>/ (capture.uart, packets.jsonl); default ${DEFAULT-VALUE}")
    Path out;

    @Option(names = "--seconds", paramLabel = "N", description = "stop after N seconds (default: until Ctrl-C)")
    Long seconds;

    @Option(names = "--quiet", description = "do not print each packet")
    boolean quiet;

    @Override
    public Integer call() throws Exception {
        ByteSource source = sourceOptions.open();
        SessionRecorder recorder;
        try {
            recorder = SessionRecorder.inNewFolder(out);
        } catch (IOException e) {
            source.close();
            throw new Cli.UserException("cannot record to " + out + ": " + e.getMessage());
        }
        PrintWriter o = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        DumpTracker tracker = new DumpTracker();
        recorder.addHealthListener(h -> {
            err.println(h.changeLine());
            err.flush();
        });
        ListenerLink link = new ListenerLink(source, recorder, tracker);
        CountDownLatch ended = new CountDownLatch(1);
        if (!quiet) {
            link.addPacketListener(p -> {
                Message m = p.message();
                String type = m.typeName() != null
                        ? m.typeName()
                        : String.format("AM 0x%02X", p.packet().am());
                o.printf(
                        "%10d %-14s to %-9s %s%n",
                        p.offset(), type, PacketSummaries.id(p.packet().dest()), PacketSummaries.summary(m));
                o.flush();
            });
        }
        link.addStatusListener(s -> {
            err.println(source.describe() + ": " + s.message());
            err.flush();
            if (s.state() == SourceStatus.State.ENDED || s.state() == SourceStatus.State.FAILED) {
                ended.countDown();
            }
        });
        Thread hook = new Thread(() -> finish(link, err, tracker), "listener-capture-exit");
        Runtime.getRuntime().addShutdownHook(hook);
        try {
            SourceOptions.start(link);
        } catch (Cli.UserException e) {
            Runtime.getRuntime().removeShutdownHook(hook);
            throw e;
        }
        err.println("recording to " + recorder.folder());
        err.flush();
        if (seconds != null) {
            ended.await(seconds, TimeUnit.SECONDS);
        } else {
            ended.await();
        }
        Runtime.getRuntime().removeShutdownHook(hook);
        finish(link, err, tracker);
        return recorder.health().ok() ? 0 : Cli.EXIT_WRITE_FAILED;
    }

    private static void finish(ListenerLink link, PrintWriter err, DumpTracker tracker) {
        link.close();
        err.print(StatsFormat.text(tracker));
        err.println("recorded " + Plural.of(link.recorder().bytes(), "byte") + ", "
                + Plural.of(link.recorder().packets(), "packet") + " in "
                + link.recorder().folder()
                + (link.recorder().health().ok()
                        ? ""
                        : "; INCOMPLETE: " + link.recorder().health().line()));
        err.flush();
    }
}
