package org.netconsole.listener.cli;

import java.io.PrintWriter;
import java.time.Duration;
import java.util.concurrent.Callable;
import java.util.concurrent.TimeUnit;
import org.netconsole.core.msg.Message;
import org.netconsole.link.cli.Cli;
import org.netconsole.link.cli.types.EastNorth;
import org.netconsole.link.cli.types.NavMoteId;
import org.netconsole.link.cli.types.NodeId;
import org.netconsole.link.cli.types.Numbers;
import org.netconsole.link.cli.types.ParsingConverter;
import org.netconsole.link.dump.PacketSummaries;
import org.netconsole.link.heard.DumpTracker;
import org.netconsole.listener.ListenerLink;
import org.netconsole.listener.control.ControlOutcome;
import org.netconsole.listener.control.ControlRequest;
import org.netconsole.listener.control.PaPower;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** `listener control ...`: CONTROL commands to NetMotes and NavMotes through the sniffer's base station. */
@Command(
        name = "control",
        mixinStandardHelpOptions = true,
        description = "Sends a CONTROL command (packet-with-ack, retried) and shows the CONTROL_ACKs."
                + " Broadcasts (--node all) need --yes.",
        subcommands = {
            ControlCommand.Restart.class,
            ControlCommand.RfPower.class,
            ControlCommand.TelemetryInterval.class,
            ControlCommand.NavReset.class
        },
        exitCodeListHeading = "%nExit status:%n",
        exitCodeList = {"0:acknowledged ok", "1:no CONTROL_ACK, or a mote refused", "2:bad input or link"})
public final class ControlCommand implements Runnable {
    @Spec
    CommandSpec spec;

    @Override
    public void run() {
        throw new picocli.CommandLine.ParameterException(
                spec.commandLine(), "missing command: restart, rf-power, telemetry-interval or nav-reset");
    }

    /** Options every control command shares. */
    static final class Common {
        @Mixin
        SourceOptions source;

        @Option(names = "--yes", description = "confirm a broadcast to every NetMote")
        boolean yes;

        @Option(
                names = "--ack-wait",
                defaultValue = "2000",
                paramLabel = "MS",
                description = "how long to wait for the CONTROL_ACK before sending again; default ${DEFAULT-VALUE} ms")
        long ackWaitMs;

        @Option(
                names = "--resends",
                defaultValue = "2",
                paramLabel = "N",
                description = "CONTROL resends when no CONTROL_ACK comes (each frame is also link-retried 3 times);"
                        + " default ${DEFAULT-VALUE}")
        int resends;
    }

    /** --pa: a CC1000 PA_POW register value 0x01..0xFF, hexadecimal or decimal. */
    static final class PaRegister extends ParsingConverter<Integer> {
        @Override
        protected Integer parse(String text) {
            return Numbers.integer(text, 0x01, 0xFF, "a PA_POW register value (0x01..0xFF)");
        }
    }

    /** What every subcommand has: the shared options and sending one request. */
    abstract static class Subcommand implements Callable<Integer> {
        @Spec
        CommandSpec spec;

        @Mixin
        Common common;

        int send(ControlRequest r) throws InterruptedException {
            return ControlCommand.send(spec, common, r);
        }
    }

    /** A subcommand addressed to one NetMote or all ({@code --node}). */
    abstract static class NodeSubcommand extends Subcommand {
        @Option(
                names = "--node",
                required = true,
                paramLabel = "ID|all",
                converter = NodeId.Converter.class,
                description = "SerialID 0..9999, or all")
        NodeId node;
    }

    static int send(CommandSpec spec, Common c, ControlRequest r) throws InterruptedException {
        PrintWriter out = spec.commandLine().getOut();
        if (r.isBroadcast() && !c.yes) {
            throw new Cli.UserException(r.describe() + " reaches every mote: add --yes to confirm");
        }
        if (c.ackWaitMs <= 0 || c.resends < 0) {
            throw new Cli.UserException(
                    c.ackWaitMs <= 0
                            ? "--ack-wait: " + c.ackWaitMs + " is not above 0 ms"
                            : "--resends: " + c.resends + " is negative");
        }
        ListenerLink link = new ListenerLink(
                c.source.open(),
                null,
                new DumpTracker(),
                c.source.dialect(),
                Duration.ofMillis(c.ackWaitMs),
                c.resends);
        SourceOptions.start(link);
        try {
            long t0 = System.nanoTime();
            ControlOutcome o;
            try {
                // the worst case: every send link-retried to the end, then a full ack wait
                long bound = (c.resends + 1) * (4 * 1000L + c.ackWaitMs) + 1000;
                o = link.control().send(r).get(bound, TimeUnit.MILLISECONDS);
            } catch (java.util.concurrent.ExecutionException | java.util.concurrent.TimeoutException e) {
                throw new Cli.UserException("CONTROL did not complete: " + e.getMessage(), 1);
            }
            double s = (System.nanoTime() - t0) / 1e9;
            out.printf(
                    "%s, seq %d: %s after %d frame%s%n",
                    r.describe(),
                    o.seq(),
                    o.linkAcked() ? "base station acknowledged" : "no link ack",
                    o.attempts(),
                    o.attempts() == 1 ? "" : "s");
            for (Message.ControlAck a : o.acks()) {
                out.printf(
                        "  CONTROL_ACK from %s: %s%n", PacketSummaries.id(a.node()), ControlOutcome.status(a.status()));
            }
            if (o.error() != null) {
                out.printf("  %s%n", o.error());
            }
            out.printf("%s in %.2f s%n", o.ok() ? "done" : "FAILED", s);
            out.flush();
            return o.ok() ? 0 : 1;
        } finally {
            link.close();
        }
    }

    @Command(name = "restart", mixinStandardHelpOptions = true, description = "Restarts one NetMote or all.")
    static final class Restart extends NodeSubcommand {
        @Override
        public Integer call() throws Exception {
            return send(ControlRequest.restart(node.address()));
        }
    }

    @Command(
            name = "rf-power",
            mixinStandardHelpOptions = true,
            description = "Sets the CC1000 RF output power (433 MHz labels; see docs/LISTENER.md).")
    static final class RfPower extends NodeSubcommand {
        @Option(names = "--dbm", paramLabel = "DBM", description = "output power in dBm, one of the table's values")
        Integer dbm;

        @Option(
                names = "--pa",
                paramLabel = "0xNN",
                converter = PaRegister.class,
                description = "raw PA_POW register value 0x01..0xFF instead of --dbm")
        Integer pa;

        @Override
        public Integer call() throws Exception {
            int reg;
            if ((dbm == null) == (pa == null)) {
                throw new Cli.UserException("give exactly one of --dbm (" + PaPower.dbmChoices() + ") or --pa 0xNN");
            }
            if (dbm != null) {
                reg = PaPower.forDbm(dbm)
                        .orElseThrow(() -> new Cli.UserException(
                                dbm + " dBm is not a CC1000 setting we label at 433 MHz; choose one of "
                                        + PaPower.dbmChoices() + " dBm, or give --pa 0xNN"))
                        .paPow();
            } else {
                reg = pa;
            }
            return send(ControlRequest.rfPower(node.address(), reg));
        }
    }

    @Command(
            name = "telemetry-interval",
            mixinStandardHelpOptions = true,
            description = "Sets how often NetMotes send TELEMETRY.")
    static final class TelemetryInterval extends NodeSubcommand {
        @Option(names = "--seconds", required = true, paramLabel = "S", description = "interval, 1..255 s")
        int seconds;

        @Override
        public Integer call() throws Exception {
            if (seconds < 1 || seconds > 255) {
                throw new Cli.UserException("--seconds: " + seconds + " is outside 1..255 s (one byte)");
            }
            return send(ControlRequest.telemetryInterval(node.address(), seconds));
        }
    }

    @Command(
            name = "nav-reset",
            mixinStandardHelpOptions = true,
            description = "Starts a new tracking session on a NavMote at a start position.")
    static final class NavReset extends Subcommand {
        @Option(
                names = "--navmote",
                required = true,
                paramLabel = "0x80NN",
                converter = NavMoteId.Converter.class,
                description = "NavMote address 0x8000..0x80FF, e.g. 0x8001")
        NavMoteId navmote;

        @Option(
                names = "--start",
                required = true,
                paramLabel = "E,N",
                converter = EastNorth.Converter.class,
                description = "start position in metres east,north of the deployment origin, within +-3276.7 m")
        EastNorth start;

        @Override
        public Integer call() throws Exception {
            long xDm = Math.round(start.east() * 10);
            long yDm = Math.round(start.north() * 10);
            if (Math.abs(xDm) > Short.MAX_VALUE || Math.abs(yDm) > Short.MAX_VALUE) {
                throw new Cli.UserException("--start: " + start + " is beyond +-3276.7 m (16-bit decimetres)");
            }
            return send(ControlRequest.navReset(navmote.address(), (int) xDm, (int) yDm));
        }
    }
}
