package org.netconsole.listener.cli;

import java.io.PrintWriter;
import java.time.Duration;
import java.util.Locale;
import java.util.concurrent.Callable;
import java.util.concurrent.TimeUnit;
import org.netconsole.app.Cli;
import org.netconsole.app.model.PacketSummaries;
import org.netconsole.core.msg.Message;
import org.netconsole.listener.ListenerLink;
import org.netconsole.listener.control.ControlClient;
import org.netconsole.listener.control.ControlOutcome;
import org.netconsole.listener.control.ControlRequest;
import org.netconsole.listener.control.PaPower;
import org.netconsole.listener.dump.DumpTracker;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** `listener control ...`: CONTROL commands to NetMotes and NavMotes through the sniffer's base station. */
@Command(name = "control", mixinStandardHelpOptions = true,
        description = "Sends a CONTROL command (packet-with-ack, retried) and shows the CONTROL_ACKs."
                + " Broadcasts (--node all) need --yes.",
        subcommands = {ControlCommand.Restart.class, ControlCommand.RfPower.class,
                ControlCommand.TelemetryInterval.class, ControlCommand.NavReset.class},
        exitCodeListHeading = "%nExit status:%n",
        exitCodeList = {"0:acknowledged ok", "1:no CONTROL_ACK, or a mote refused", "2:bad input or link"})
public final class ControlCommand implements Runnable {
    @Spec
    CommandSpec spec;

    @Override
    public void run() {
        throw new picocli.CommandLine.ParameterException(spec.commandLine(),
                "missing command: restart, rf-power, telemetry-interval or nav-reset");
    }

    /** Options every control command shares. */
    static final class Common {
        @Mixin
        SourceOptions source;

        @Option(names = "--yes", description = "confirm a broadcast to every NetMote")
        boolean yes;

        @Option(names = "--ack-wait", defaultValue = "2000", paramLabel = "MS",
                description = "how long to wait for the CONTROL_ACK before sending again; default ${DEFAULT-VALUE} ms")
        long ackWaitMs;

        @Option(names = "--resends", defaultValue = "2", paramLabel = "N",
                description = "CONTROL resends when no CONTROL_ACK comes (each frame is also link-retried 3 times);"
                        + " default ${DEFAULT-VALUE}")
        int resends;
    }

    static int parseNode(String s) {
        if (s.strip().toLowerCase(Locale.ROOT).equals("all")) {
            return ControlRequest.BROADCAST;
        }
        try {
            int id = parseHexOrDecimal(s);
            if (id < 0 || id > 9999) {
                throw new Cli.UserException("node " + s + " is not a NetMote SerialID (0..9999, id = 100*col + row) or 'all'");
            }
            return id;
        } catch (NumberFormatException e) {
            throw new Cli.UserException("bad node '" + s + "' (a SerialID such as 101, or 'all')");
        }
    }

    /** "0x1F" or "31"; callers turn the NumberFormatException into their own message. */
    static int parseHexOrDecimal(String s) {
        String v = s.strip().toLowerCase(Locale.ROOT);
        return v.startsWith("0x") ? Integer.parseInt(v.substring(2), 16) : Integer.parseInt(v);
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
        @Option(names = "--node", required = true, paramLabel = "ID|all", description = "SerialID, or all")
        String node;
    }

    static int send(CommandSpec spec, Common c, ControlRequest r) throws InterruptedException {
        PrintWriter out = spec.commandLine().getOut();
        if (r.isBroadcast() && !c.yes) {
            throw new Cli.UserException(r.describe() + " reaches every mote: add --yes to confirm");
        }
        if (c.ackWaitMs <= 0 || c.resends < 0) {
            throw new Cli.UserException("--ack-wait must be positive and --resends not negative");
        }
        ListenerLink link = new ListenerLink(c.source.open(), null, new DumpTracker(), c.source.dialect(),
                Duration.ofMillis(c.ackWaitMs), c.resends);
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
            out.printf("%s, seq %d: %s after %d frame%s%n", r.describe(), o.seq(),
                    o.linkAcked() ? "base station acknowledged" : "no link ack", o.attempts(), o.attempts() == 1 ? "" : "s");
            for (Message.ControlAck a : o.acks()) {
                out.printf("  CONTROL_ACK from %s: %s%n", PacketSummaries.id(a.node()), ControlOutcome.status(a.status()));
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
            return send(ControlRequest.restart(parseNode(node)));
        }
    }

    @Command(name = "rf-power", mixinStandardHelpOptions = true,
            description = "Sets the CC1000 RF output power (433 MHz labels; see docs/LISTENER.md).")
    static final class RfPower extends NodeSubcommand {
        @Option(names = "--dbm", paramLabel = "DBM", description = "output power in dBm, one of the table's values")
        Integer dbm;
        @Option(names = "--pa", paramLabel = "0xNN", description = "raw PA_POW register value 0x01..0xFF instead of --dbm")
        String pa;

        @Override
        public Integer call() throws Exception {
            int reg;
            if ((dbm == null) == (pa == null)) {
                throw new Cli.UserException("give exactly one of --dbm (" + PaPower.dbmChoices() + ") or --pa 0xNN");
            }
            if (dbm != null) {
                reg = PaPower.forDbm(dbm).orElseThrow(() -> new Cli.UserException(
                        dbm + " dBm is not a CC1000 setting we label at 433 MHz; choose one of " + PaPower.dbmChoices()
                                + " dBm, or give --pa 0xNN")).paPow();
            } else {
                try {
                    reg = parseHexOrDecimal(pa);
                } catch (NumberFormatException e) {
                    throw new Cli.UserException("bad --pa '" + pa + "' (expected 0x01..0xFF)");
                }
                if (reg < 1 || reg > 0xFF) {
                    throw new Cli.UserException("--pa must be 0x01..0xFF, not " + pa);
                }
            }
            return send(ControlRequest.rfPower(parseNode(node), reg));
        }
    }

    @Command(name = "telemetry-interval", mixinStandardHelpOptions = true,
            description = "Sets how often NetMotes send TELEMETRY.")
    static final class TelemetryInterval extends NodeSubcommand {
        @Option(names = "--seconds", required = true, paramLabel = "S", description = "interval, 1..255 s")
        int seconds;

        @Override
        public Integer call() throws Exception {
            if (seconds < 1 || seconds > 255) {
                throw new Cli.UserException("--seconds must be 1..255 (one byte), not " + seconds);
            }
            return send(ControlRequest.telemetryInterval(parseNode(node), seconds));
        }
    }

    @Command(name = "nav-reset", mixinStandardHelpOptions = true,
            description = "Starts a new tracking session on a NavMote at a start position.")
    static final class NavReset extends Subcommand {
        @Option(names = "--navmote", required = true, paramLabel = "0x80NN", description = "NavMote address, e.g. 0x8001")
        String navmote;
        @Option(names = "--start", required = true, paramLabel = "E,N",
                description = "start position in metres east,north of the deployment origin")
        String start;

        @Override
        public Integer call() throws Exception {
            int addr;
            try {
                addr = parseHexOrDecimal(navmote);
            } catch (NumberFormatException e) {
                throw new Cli.UserException("bad --navmote '" + navmote + "' (e.g. 0x8001)");
            }
            if (addr < 0x8000 || addr > 0x80FF) {
                throw new Cli.UserException("--navmote must be 0x8000..0x80FF, not " + navmote);
            }
            String[] parts = start.split(",");
            double e;
            double n;
            try {
                if (parts.length != 2) {
                    throw new NumberFormatException();
                }
                e = Double.parseDouble(parts[0].strip());
                n = Double.parseDouble(parts[1].strip());
            } catch (NumberFormatException ex) {
                throw new Cli.UserException("bad --start '" + start + "' (expected E,N in metres, e.g. 12.5,-3)");
            }
            long xDm = Math.round(e * 10);
            long yDm = Math.round(n * 10);
            if (Math.abs(xDm) > Short.MAX_VALUE || Math.abs(yDm) > Short.MAX_VALUE || !Double.isFinite(e) || !Double.isFinite(n)) {
                throw new Cli.UserException("--start must be within +-3276.7 m (16-bit decimetres)");
            }
            return send(ControlRequest.navReset(addr, (int) xDm, (int) yDm));
        }
    }
}
