package org.netconsole.app.gui;

import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.netconsole.app.session.Settings;
import org.netconsole.link.cli.LinkOptions;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** {@code netconsole gui} (also what {@code netconsole} with no arguments runs): the operator window. */
@Command(
        name = "gui",
        mixinStandardHelpOptions = true,
        description = "Open the operator window (the default with no arguments).")
public final class GuiCommand implements Callable<Integer> {
    @Mixin
    LinkOptions.OptionalSource source;

    @Option(
            names = "--record-dir",
            paramLabel = "DIR",
            description = "folder for per-connection recordings (default: the saved setting, ~/netconsole)")
    Path recordDir;

    @Option(names = "--no-demo", description = "do not open the bundled demo field test when no source is given")
    boolean noDemo;

    @Override
    public Integer call() throws InterruptedException {
        NetConsoleGui.launchAndWait(options(Settings.user()));
        return 0;
    }

    /**
     * The window's options from the command line; also when picocli never parsed one ({@code netconsole} with no
     * arguments runs this command directly, its mixin then unset).
     */
    MainWindow.Options options(Settings settings) {
        Path base = recordDir != null ? recordDir : settings.recordingBase();
        String spec =
                source == null || source.spec() == null ? null : source.spec().text();
        return new MainWindow.Options(base, settings, spec, !noDemo && spec == null);
    }
}
