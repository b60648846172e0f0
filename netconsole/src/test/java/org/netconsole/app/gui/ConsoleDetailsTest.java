package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.awt.Dimension;
import java.awt.Rectangle;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Clock;
import java.time.Instant;
import java.time.ZoneOffset;
import java.util.List;
import java.util.Random;
import javax.swing.JButton;
import javax.swing.JLabel;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.JPanel;
import javax.swing.JTextField;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.model.LiveModel;
import org.netconsole.app.model.TestFrames;
import org.netconsole.core.msg.Message;
import org.netconsole.link.dump.PacketInput;
import org.netconsole.link.replay.Replays;
import org.netconsole.maps.export.ExportFormat;
import org.netconsole.toolkit.EdtWatchdog;

/** Issue 15's details of the window that need no display: status bar, packets counters, layout rules, help, wording. */
@ExtendWith(EdtWatchdog.class)
class ConsoleDetailsTest {

    @Test
    void theStatusBarAlwaysShowsTheLatestMessageCutWithItsWholeTextInTheTooltipAndLogsWhatMatters() throws Exception {
        Clock clock = Clock.fixed(Instant.parse("2026-12-13T10:42:07Z"), ZoneOffset.UTC);
        EventLog log = new EventLog(clock);
        StatusBar bar = EdtWatchdog.exempt("building the bar", () -> new StatusBar(log));
        SwingUtilities.invokeAndWait(() -> {
            bar.update(
                    org.netconsole.app.model.ModelSnapshot.EMPTY,
                    new AppController.SourceInfo(
                            "x",
                            true,
                            null,
                            Path.of(
                                    "/home/operator/netconsole/2026-12-13T10-42-07-a-long-folder-name-on-a-field-laptop"),
                            null));
            String error = "cannot connect: serial@/dev/ttyUSB7: port /dev/ttyUSB7 does not exist (is the RelayMote "
                    + "plugged in? the ports are listed in the picker beside the source field)";
            bar.error(error);
            bar.setSize(900, 30);
            bar.doLayout();
            JLabel message = bar.messageLabel();
            // the counters and the folder leave the message its room; what does not fit is in the tooltip
            assertThat(message.getWidth()).isGreaterThanOrEqualTo(StatusBar.MIN_MESSAGE_PX);
            assertThat(message.getX() + message.getWidth()).isLessThanOrEqualTo(900);
            assertThat(message.getToolTipText())
                    .contains(error.replace("<", "&lt;"))
                    .contains("10:42:07");
            assertThat(message.getForeground()).isEqualTo(StatusBar.errorColor());
            // a narrower bar: the folder is shortened first, the message keeps its minimum
            bar.setSize(700, 30);
            bar.doLayout();
            assertThat(message.getWidth()).isGreaterThanOrEqualTo(StatusBar.MIN_MESSAGE_PX);
            assertThat(component(bar, "status.recording").getWidth())
                    .isLessThan(component(bar, "status.recording").getPreferredSize().width);
            // passing messages are shown, not logged; warnings and errors are both
            bar.setMessage("time cursor at 12.0 s");
            bar.warn("0x8001 session 1: K 0.85 is outside the usual 0.3-0.8");
            bar.info("connected to sf@localhost:9002");
            assertThat(bar.message()).isEqualTo("connected to sf@localhost:9002");
            assertThat(log.events())
                    .extracting(EventLog.Event::level)
                    .containsExactly(EventLog.Level.ERROR, EventLog.Level.WARNING, EventLog.Level.INFO);
            assertThat(log.events().get(0).time()).isEqualTo(clock.instant());
            assertThat(log.events()).noneMatch(e -> e.text().startsWith("time cursor"));
        });
    }

    @Test
    void packetsShownFollowTheFilterWithoutAnotherSnapshot() throws Exception {
        LiveModel m = new LiveModel();
        TestFrames f = new TestFrames();
        f.add(TestFrames.telemetry(101, 0, 1, 1, 0, List.of(new Message.Neighbour(0x8001, 9))));
        f.add(TestFrames.telemetry(202, 101, 2, 1, 0, List.of()));
        f.add(TestFrames.telemetry(303, 202, 3, 1, 0, List.of()));
        byte[] bytes = f.bytes();
        m.onBytes(bytes, 0, bytes.length, 1);
        var snap = m.snapshot();
        PacketsView v = EdtWatchdog.exempt("building the view", PacketsView::new);
        SwingUtilities.invokeAndWait(() -> {
            v.update(snap);
            assertThat(v.counters()).startsWith("3 packets · 3 shown");
            // the replay ended: no snapshot comes any more, the count still follows the filter
            ((JTextField) component(v, "packetNode")).setText("202");
            assertThat(v.counters()).startsWith("3 packets · 2 shown"); // from 202, and 303's naming it its parent
            ((JTextField) component(v, "packetNode")).setText("");
            assertThat(v.counters()).startsWith("3 packets · 3 shown").contains("0 CRC errors");
        });
    }

    @Test
    void savedBoundsAreClampedIntoAScreenAndTheDefaultSizeComesFromTheScreen() {
        List<Rectangle> laptop = List.of(new Rectangle(0, 0, 1366, 768));
        // last run on a 2560 x 1440 monitor: shrunk and moved onto the laptop's screen
        assertThat(WindowLayout.clamp(new Rectangle(900, 500, 1600, 1000), laptop))
                .isEqualTo(new Rectangle(0, 0, 1366, 768));
        assertThat(WindowLayout.clamp(new Rectangle(300, 100, 1100, 650), laptop))
                .isEqualTo(new Rectangle(266, 100, 1100, 650));
        // on a monitor that is gone: the default for the screen there is
        assertThat(WindowLayout.clamp(new Rectangle(3000, 200, 1400, 900), laptop))
                .isEqualTo(new Rectangle(0, 0, 1366, 768));
        // never smaller than the layout's minimum
        assertThat(WindowLayout.clamp(new Rectangle(10, 10, 300, 200), laptop).getSize())
                .isEqualTo(WindowLayout.MINIMUM);
        // a laptop's screen is filled; a large one gets nine tenths, centred
        assertThat(WindowLayout.defaultBounds(new Rectangle(0, 0, 1280, 720)))
                .isEqualTo(new Rectangle(0, 0, 1280, 720));
        assertThat(WindowLayout.defaultBounds(new Rectangle(0, 0, 1920, 1080)))
                .isEqualTo(new Rectangle(120, 54, 1680, 972));
        // two screens: the one the window overlaps most
        List<Rectangle> two = List.of(new Rectangle(0, 0, 1920, 1080), new Rectangle(1920, 0, 1366, 768));
        assertThat(WindowLayout.clamp(new Rectangle(2000, 50, 1400, 900), two))
                .isEqualTo(new Rectangle(1920, 0, 1366, 768));
    }

    @Test
    void aWrappingRowAsksForTheHeightOfAllItsRows() throws Exception {
        SwingUtilities.invokeAndWait(() -> {
            JPanel row = new JPanel(new WrapLayout(java.awt.FlowLayout.LEFT, 6, 2));
            for (int i = 0; i < 6; i++) {
                JButton b = new JButton("button " + i);
                b.setPreferredSize(new Dimension(150, 30));
                row.add(b);
            }
            row.setSize(2000, 10);
            int one = row.getPreferredSize().height;
            row.setSize(400, 10); // two buttons a row: three rows
            assertThat(row.getPreferredSize().height)
                    .isGreaterThanOrEqualTo(3 * 30)
                    .isGreaterThan(2 * one);
        });
    }

    @Test
    void randomBytesAreNotACaptureAndSaySoInOneLine(@TempDir Path dir) throws Exception {
        byte[] junk = new byte[20_000];
        new Random(15).nextBytes(junk);
        for (int i = 0; i < junk.length; i++) {
            if (junk[i] == 0x7e) {
                junk[i] = 0x55; // no frame delimiter: nothing but noise
            }
        }
        Path f = dir.resolve("noise.bin");
        Files.write(f, junk);
        assertThatThrownBy(() -> Replays.open(f, 57600))
                .isInstanceOf(PacketInput.InputException.class)
                .hasMessage(f + ": not a RelayMote capture or a NetConsole dump (no valid frame in 20000 bytes)");
    }

    @Test
    void helpListsEveryBundledLibraryWithItsVersionAndLicenceAndTheMenusShortcuts() throws Exception {
        List<HelpMenu.Library> libs = HelpMenu.libraries();
        assertThat(libs)
                .extracting(HelpMenu.Library::name)
                .contains("FlatLaf", "JFreeChart", "Jackson Databind", "picocli", "jSerialComm", "commonmark-java");
        // each at the version this build resolves: its jar is on the class path the tests run with
        String cp = System.getProperty("java.class.path").replace('\\', '/');
        assertThat(libs).allSatisfy(l -> {
            String[] ga = l.coordinates().split(":");
            String jar = "/" + ga[0].replace('.', '/') + "/" + ga[1] + "/" + l.version() + "/" + ga[1] + "-"
                    + l.version() + ".jar";
            assertThat(cp).as(l.coordinates()).contains(jar);
        });
        assertThat(libs).allSatisfy(l -> assertThat(l.licence()).isNotBlank());
        assertThat(HelpMenu.version()).isNotEmpty().doesNotContain("${");
        SwingUtilities.invokeAndWait(() -> {
            JMenuBar bar = new JMenuBar();
            JMenu edit = new JMenu("Edit");
            edit.add(new JMenuItem(UiAction.of("Undo", () -> {}).ctrl(java.awt.event.KeyEvent.VK_Z)));
            JMenu sub = new JMenu("Sub");
            sub.add(new JMenuItem(UiAction.of("Event log", () -> {}).ctrlShift(java.awt.event.KeyEvent.VK_E)));
            edit.add(sub);
            bar.add(edit);
            List<HelpMenu.Shortcut> s = HelpMenu.shortcuts(bar);
            assertThat(s)
                    .contains(
                            new HelpMenu.Shortcut("Ctrl+Z", "Edit > Undo"),
                            new HelpMenu.Shortcut("Ctrl+Shift+E", "Edit > Sub > Event log"));
            assertThat(s).anySatisfy(x -> assertThat(x.action()).contains("K 0.001"));
        });
    }

    @Test
    void theBundledDocumentationRendersTablesAndLeavesPicturesAsTheirCaptions() throws Exception {
        String html = DocsWindow.html("| a | b |\n| --- | --- |\n| 1 | 2 |\n\n![Trajectory view](screenshots/t.png)\n");
        assertThat(html)
                .contains("<table>")
                .contains("<td>1</td>")
                .contains("[picture: Trajectory view]")
                .doesNotContain("<img");
        var doc = DocsWindow.document("docs/GUI.md");
        assertThat(doc.getText(0, doc.getLength())).contains("NetConsole operator window");
    }

    @Test
    void wordingOfTheWindow() {
        assertThat(ExportPresenter.label(ExportFormat.GEOJSON)).isEqualTo("GeoJSON");
        assertThat(ExportPresenter.label(ExportFormat.GPX)).isEqualTo("GPX");
        // one definition of a duplicate: lines received more than once (the Listener's compare counts them so)
        var c = new org.netconsole.app.model.LiveModel();
        TestFrames f = new TestFrames();
        for (int i = 0; i < 3; i++) {
            f.add(TestFrames.exfil(303, 0x8001, 1, 1, TestFrames.sample(2)));
        }
        f.add(TestFrames.exfil(303, 0x8001, 1, 2, TestFrames.sample(4)));
        f.add(TestFrames.exfil(404, 0x8001, 1, 2, TestFrames.sample(4)));
        byte[] b = f.bytes();
        c.onBytes(b, 0, b.length, 1);
        var s = c.snapshot().sessions().get(0);
        assertThat(s.duplicated()).isEqualTo(2); // lines 1 and 2
        assertThat(s.duplicates()).isEqualTo(3); // two extra copies of line 1, one of line 2
    }

    private static java.awt.Component component(java.awt.Container c, String name) {
        java.awt.Component f = MainWindowGuiTest.find(c, name);
        if (f == null) {
            throw new AssertionError(name);
        }
        return f;
    }
}
