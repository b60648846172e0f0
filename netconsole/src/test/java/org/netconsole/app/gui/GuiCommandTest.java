package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.netconsole.app.Main;
import picocli.CommandLine;

/** The window's options from the command line, and from {@code netconsole} with no arguments at all. */
class GuiCommandTest {
    @Test
    void noArgumentsAtAllOpenTheDemo() {
        // Main runs the command directly when there is no subcommand: nothing of it was parsed
        MainWindow.Options o = new GuiCommand().options(GuiTestSupport.freshSettings("gui-noargs"));
        assertThat(o.source()).isNull();
        assertThat(o.demo()).isTrue();
    }

    @Test
    void aSourceIsOpenedAtStartInsteadOfTheDemo() {
        GuiCommand c = new GuiCommand();
        new CommandLine(c).parseArgs("--source", "sf@127.0.0.1:9002");
        MainWindow.Options o = c.options(GuiTestSupport.freshSettings("gui-source"));
        assertThat(o.source()).isEqualTo("sf@127.0.0.1:9002");
        assertThat(o.demo()).isFalse();
    }

    @Test
    void noDemoMeansAnEmptyWindow() {
        GuiCommand c = new GuiCommand();
        Main.commandLine(); // the jar's command tree builds with this command in it
        new CommandLine(c).parseArgs("--no-demo");
        assertThat(c.options(GuiTestSupport.freshSettings("gui-nodemo")).demo()).isFalse();
    }
}
