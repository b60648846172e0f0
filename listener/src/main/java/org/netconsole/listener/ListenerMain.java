package org.netconsole.listener;

import java.nio.file.Path;
import javax.swing.SwingUtilities;
import org.netconsole.link.cli.Cli;
import org.netconsole.link.cli.LinkOptions;
import org.netconsole.link.cli.types.InputFile;
import org.netconsole.listener.gui.ListenerFrame;
import org.netconsole.listener.map.Deployment;
import org.netconsole.maps.GeoMap;
import org.netconsole.maps.MapException;
import org.netconsole.maps.MapLibrary;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** The Listener: GUI with no arguments, otherwise the named headless tool. */
@Command(
        name = "listener",
        mixinStandardHelpOptions = true,
        version = "NetConsole Listener 0.1.0",
        description = "Sniffs the NavMote dump, compares it with what reached the RelayMote, controls NetMotes.",
        subcommands = {
            CommandLine.HelpCommand.class,
            org.netconsole.listener.cli.CaptureCommand.class,
            org.netconsole.listener.cli.StatsCommand.class,
            org.netconsole.listener.cli.CompareCommand.class,
            org.netconsole.listener.cli.ControlCommand.class,
        })
public final class ListenerMain implements Runnable {

    @Option(
            names = "--deployment",
            paramLabel = "FILE",
            converter = InputFile.Converter.class,
            description = "deployment file (JSON: origin, spacing, netmotes, map); default a 10 m grid at the origin")
    Path deployment;

    @Option(
            names = "--map",
            paramLabel = "SIDECAR|ID",
            description =
                    "a map to draw under the NetMotes: a sidecar file, or a bundled map id (stadium, building, test-area)")
    String map;

    @Option(
            names = "--record",
            paramLabel = "DIR",
            defaultValue = "recordings",
            description = "live sessions are recorded to DIR/<date-time>/; default ${DEFAULT-VALUE}")
    Path record;

    @Mixin
    LinkOptions.OptionalSource source;

    public static void main(String[] args) {
        CommandLine cl = Cli.newCommandLine(new ListenerMain());
        int code = Cli.runMain("listener", cl, args);
        CommandLine.ParseResult pr = cl.getParseResult();
        boolean gui = code == 0
                && pr != null
                && !pr.hasSubcommand()
                && !pr.isUsageHelpRequested()
                && !pr.isVersionHelpRequested();
        if (!gui) {
            System.exit(code); // the GUI's window ends the JVM itself when it closes
        }
    }

    public static int run(String... args) {
        return Cli.newCommandLine(new ListenerMain()).execute(args);
    }

    @Override
    public void run() {
        Deployment dep = deployment == null ? Deployment.DEFAULT : Deployment.read(deployment);
        GeoMap geo = null;
        try {
            if (map != null && !map.endsWith(".json") && MapLibrary.bundledIds().contains(map)) {
                geo = new MapLibrary(null).load(map);
            } else if (map != null || dep.map() != null) {
                geo = MapLibrary.loadFile(map != null ? Path.of(map) : dep.map());
            }
        } catch (MapException e) {
            throw new Cli.UserException((map != null ? map : dep.map()) + ": " + e.getMessage());
        }
        GeoMap g = geo;
        SwingUtilities.invokeLater(() -> {
            org.netconsole.toolkit.LookAndFeel.install(false); // the same look as NetConsole
            ListenerFrame f = new ListenerFrame(dep, g, record);
            f.exitOnClose();
            f.setLocationByPlatform(true);
            f.setVisible(true);
            if (source.spec() != null) {
                f.connect(source.spec().text());
            }
        });
    }
}
