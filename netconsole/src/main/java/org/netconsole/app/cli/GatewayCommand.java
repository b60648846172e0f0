package org.netconsole.app.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.net.InetAddress;
import java.nio.file.Path;
import java.time.LocalTime;
import java.time.format.DateTimeFormatter;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import org.netconsole.app.gateway.Gateway;
import org.netconsole.app.gateway.GatewayConfig;
import org.netconsole.core.source.ByteSink;
import org.netconsole.core.source.ByteSource;
import org.netconsole.link.cli.Cli;
import org.netconsole.link.cli.LinkOptions;
import org.netconsole.link.cli.types.Choices;
import org.netconsole.link.cli.types.PortOrOff;
import org.netconsole.link.record.SessionRecorder;
import org.netconsole.link.sf.SfVersion;
import org.netconsole.link.source.FanOutSink;
import org.netconsole.link.source.RecordingSink;
import org.netconsole.link.source.SourceSpec;
import org.netconsole.link.source.Sources;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code gateway --source serial@PORT:BAUD}: one process owns the serial port and serves it as a
 * TinyOS 1.x and 2.x SerialForwarder at once. Runs until interrupted (Ctrl-C) or for --duration.
 */
@Command(
        name = "gateway",
        mixinStandardHelpOptions = true,
        description = {
            "Serves one serial link to many consoles as a TinyOS 1.x and 2.x SerialForwarder.",
            "Read-only unless --allow-write (the link-level acks motes ask for are",
            "answered either way, as SerialForwarder does).",
            "Exit status: 0 after a clean stop (--duration, Ctrl-C or SIGTERM: the",
            "recording is flushed to disk and a final status line printed), 1 when the",
            "serial port or a TCP port cannot be opened, 2 on bad arguments, 3 when",
            "--record could not write everything received (a full disk: the holes are",
            "marked in the recording)."
        })
public final class GatewayCommand implements Callable<Integer> {
    private static final DateTimeFormatter TIME = DateTimeFormatter.ofPattern("HH:mm:ss.SSS");

    @Mixin
    LinkOptions.Source source;

    @Option(
            names = "--sf1",
            paramLabel = "PORT|off",
            defaultValue = "9001",
            converter = PortOrOff.Converter.class,
            description = "TinyOS 1.x SerialForwarder port (default ${DEFAULT-VALUE}; 0 = any free port; off)")
    PortOrOff sf1;

    @Option(
            names = "--sf2",
            paramLabel = "PORT|off",
            defaultValue = "9002",
            converter = PortOrOff.Converter.class,
            description = "TinyOS 2.x SerialForwarder port (default ${DEFAULT-VALUE}; 0 = any free port; off)")
    PortOrOff sf2;

    @Option(
            names = "--bind",
            paramLabel = "ADDR",
            defaultValue = "127.0.0.1",
            converter = Choices.AddressConverter.class,
            description = "address to listen on (default ${DEFAULT-VALUE}; 0.0.0.0 exposes the motes to the network)")
    InetAddress bind;

    @Option(
            names = "--allow-write",
            description = "pass packets from clients to the serial port (packet-with-ack, retried)")
    boolean allowWrite;

    @Mixin
    LinkOptions.DialectOption dialect;

    @Option(
            names = "--queue",
            paramLabel = "PACKETS",
            defaultValue = "" + GatewayConfig.DEFAULT_QUEUE,
            description =
                    "per-client queue; a client that falls this far behind loses packets (default ${DEFAULT-VALUE})")
    int queue;

    @Option(
            names = "--record",
            paramLabel = "DIR",
            description =
                    "record every byte read (capture.uart) and every packet (packets.jsonl) in a new folder under DIR")
    Path record;

    @Option(
            names = "--status-every",
            paramLabel = "SECONDS",
            defaultValue = "10",
            description = "print a status line this often (default ${DEFAULT-VALUE}; 0 = never)")
    int statusEvery;

    @Option(
            names = "--duration",
            paramLabel = "SECONDS",
            defaultValue = "0",
            description = "stop after this long (default 0: run until interrupted)")
    long duration;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        PrintWriter out = spec.commandLine().getOut();
        GatewayConfig config = config();
        SourceSpec sourceSpec = source.spec();
        if (sourceSpec instanceof SourceSpec.Replay) {
            throw new Cli.UserException(
                    "--source must be a live link (serial@PORT[:BAUD] or sf@HOST[:PORT]), not a file");
        }
        Object logLock = new Object();
        java.util.function.Consumer<String> log = line -> {
            synchronized (logLock) {
                out.println(LocalTime.now().format(TIME) + " " + line);
                out.flush();
            }
        };
        ByteSource link = Sources.live().open(sourceSpec);
        // The transport also carries the link-level acks a read-only gateway gives the motes.
        Gateway gateway = new Gateway(config, link::write, log);
        SessionRecorder[] recorder = {null};
        Stopper stopper = new Stopper(link, gateway, recorder, log);
        try {
            try {
                gateway.start();
            } catch (Gateway.BindFailure e) {
                throw new Cli.UserException(
                        e.getMessage()
                                + (e.getMessage().contains(" is taken")
                                        ? "; choose another with " + (e.version() == SfVersion.V1 ? "--sf1" : "--sf2")
                                                + " PORT or turn it off"
                                        : ""),
                        1);
            }
            List<ByteSink> sinks = new ArrayList<>();
            sinks.add(gateway);
            if (record != null) {
                try {
                    recorder[0] = SessionRecorder.inNewFolder(record);
                } catch (IOException e) {
                    throw new Cli.UserException("cannot record under " + record + ": " + e.getMessage(), 1);
                }
                sinks.add(new RecordingSink(recorder[0]));
                recorder[0].addHealthListener(h -> log.accept(h.changeLine()));
            }
            AtomicBoolean recordFailed = new AtomicBoolean();
            FanOutSink fan = new FanOutSink(
                    (sink, e) -> {
                        if (!(sink instanceof RecordingSink) || recordFailed.compareAndSet(false, true)) {
                            log.accept("error: " + e.getMessage());
                        }
                    },
                    sinks.toArray(ByteSink[]::new));
            try {
                link.start(fan);
            } catch (IOException e) {
                throw new Cli.UserException(e.getMessage(), 1);
            }
            log.accept("gateway: " + link.describe() + " served as " + served(gateway) + " on "
                    + config.bind().getHostAddress()
                    + (config.allowWrite()
                            ? ", client writes go to the motes as "
                                    + config.writeDialect().id()
                            : ", read-only")
                    + (recorder[0] != null ? ", recording to " + recorder[0].folder() : ""));
            if (!config.bind().isLoopbackAddress()) {
                log.accept("gateway: warning: listening on " + config.bind().getHostAddress()
                        + ", so other machines can read the motes' traffic"
                        + (config.allowWrite() ? " and send them commands" : ""));
            }
            SessionRecorder rec = recorder[0];
            runUntilStopped(stopper, () -> gateway.status().line() + recorderPart(rec), log);
            return stopper.exitCode();
        } finally {
            stopper.stop(null);
        }
    }

    /**
     * The one way the gateway stops, whoever asks (the end of --duration, Ctrl-C or SIGTERM, the
     * JVM shutting down): the link first, so nothing arrives at a closed gateway or recorder; then
     * the gateway (no more accepts, clients told); then the recording, flushed and fsynced (closing
     * marks a hole still open); then the final status line with the recording's state. Once only.
     */
    private static final class Stopper {
        private final ByteSource link;
        private final Gateway gateway;
        private final SessionRecorder[] recorder;
        private final java.util.function.Consumer<String> log;
        private boolean stopped;
        private boolean recordingIncomplete;

        Stopper(ByteSource link, Gateway gateway, SessionRecorder[] recorder, java.util.function.Consumer<String> log) {
            this.link = link;
            this.gateway = gateway;
            this.recorder = recorder;
            this.log = log;
        }

        /** @param why a note for the final line ("SIGTERM"), or null */
        synchronized void stop(String why) {
            if (stopped) {
                return;
            }
            stopped = true;
            boolean wasStarted = gateway.port(SfVersion.V1) > 0 || gateway.port(SfVersion.V2) > 0;
            link.close();
            gateway.close();
            SessionRecorder r = recorder[0];
            String recording = "";
            if (r != null) {
                try {
                    r.close();
                    recording = "; recording flushed to " + r.folder();
                } catch (IOException e) {
                    recording = "; recording NOT flushed: " + e.getMessage();
                    recordingIncomplete = true;
                }
            }
            if (wasStarted) {
                log.accept("gateway: stopped" + (why != null ? " (" + why + ")" : "") + recording + "; "
                        + gateway.status().line() + recorderPart(r));
            }
            if (r != null && !r.health().ok()) {
                recordingIncomplete = true;
                log.accept("gateway: the recording in " + r.folder() + " is incomplete: "
                        + r.health().line());
            }
        }

        /** 0, or {@link Cli#EXIT_WRITE_FAILED} when the recording missed data or could not be synced. */
        synchronized int exitCode() {
            return recordingIncomplete ? Cli.EXIT_WRITE_FAILED : 0;
        }
    }

    /** " | REC ..." for the status line; nothing when not recording. */
    static String recorderPart(SessionRecorder r) {
        return r == null ? "" : " | " + r.health().line();
    }

    private void runUntilStopped(
            Stopper stopper, java.util.function.Supplier<String> statusLine, java.util.function.Consumer<String> log)
            throws InterruptedException {
        CountDownLatch stop = new CountDownLatch(1);
        String[] why = {null};
        // Ctrl-C and SIGTERM end the wait below, so the stop runs here and the exit status is the
        // command's (0, or 3 for an incomplete recording); a JVM shutting down for another reason
        // still stops through the hook.
        List<Runnable> restore = Signals.onInterrupt(name -> {
            why[0] = name;
            stop.countDown();
        });
        Thread hook = new Thread(() -> stopper.stop("JVM shutting down"), "gateway-shutdown");
        Runtime.getRuntime().addShutdownHook(hook);
        try {
            long end = duration > 0 ? System.nanoTime() + TimeUnit.SECONDS.toNanos(duration) : Long.MAX_VALUE;
            long every = statusEvery > 0 ? TimeUnit.SECONDS.toNanos(statusEvery) : Long.MAX_VALUE;
            long next = statusEvery > 0 ? System.nanoTime() + every : Long.MAX_VALUE;
            while (true) {
                long now = System.nanoTime();
                long wake = Math.min(end, next);
                if (now >= end) {
                    break;
                }
                if (stop.await(Math.max(1, wake - now), TimeUnit.NANOSECONDS)) {
                    break;
                }
                if (System.nanoTime() >= next) {
                    log.accept(statusLine.get());
                    next += every;
                }
            }
            stopper.stop(why[0]);
        } finally {
            restore.forEach(Runnable::run);
            try {
                Runtime.getRuntime().removeShutdownHook(hook);
            } catch (IllegalStateException shuttingDown) {
                // the hook is running or has run
            }
        }
    }

    private static String served(Gateway g) {
        List<String> parts = new ArrayList<>();
        for (SfVersion v : SfVersion.values()) {
            if (g.port(v) > 0) {
                parts.add(v.label() + " SerialForwarder port " + g.port(v));
            }
        }
        return String.join(" and ", parts);
    }

    private GatewayConfig config() {
        if (queue < 1 || queue > GatewayConfig.MAX_QUEUE) {
            throw new Cli.UserException(
                    "--queue: expected 1.." + GatewayConfig.MAX_QUEUE + " packets per client, not " + queue);
        }
        if (statusEvery < 0) {
            throw new Cli.UserException("--status-every: " + statusEvery + " is negative (0: no status lines)");
        }
        if (duration < 0) {
            throw new Cli.UserException("--duration: " + duration + " is negative (0: until interrupted)");
        }
        if (sf1.off() && sf2.off()) {
            throw new Cli.UserException(
                    "--sf1 and --sf2 are both off: the gateway must serve at least one SerialForwarder" + " version");
        }
        if (!sf1.off() && sf1.port() > 0 && sf1.equals(sf2)) {
            throw new Cli.UserException(
                    "--sf2: " + sf2 + " is --sf1's port too; the two versions need their own ports");
        }
        return GatewayConfig.defaults()
                .withBind(bind)
                .withPorts(sf1.port(), sf2.port())
                .withWrite(allowWrite, dialect.dialect())
                .withQueue(queue);
    }
}
