package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.netconsole.app.gui.GuiTestSupport.await;
import static org.netconsole.app.gui.GuiTestSupport.onEdt;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;
import javax.swing.JRadioButtonMenuItem;
import org.assertj.swing.fixture.FrameFixture;
import org.junit.jupiter.api.Test;
import org.netconsole.app.model.TestFrames;
import org.netconsole.app.session.Knobs;
import org.netconsole.app.session.SessionDocument;
import org.netconsole.core.msg.Message;
import org.netconsole.core.testing.SyntheticWalk;
import org.netconsole.maps.matching.ControlPoint;

/**
 * Guard rails and finish of the window (issue 15 sections 3 and 5) on the demo: the badge and the event
 * log line for implausible values (dr-core's Plausibility, as the CLI warns), dragging S on the map still
 * moves the start as one undo step, View > Map marks the map shown, Help > About lists the libraries,
 * and a file of random bytes replayed says it is not a capture.
 */
class GuardRailsGuiTest extends WindowTest {

    @Test
    void implausibleValuesGetABadgeAndALineInTheEventLog() throws Exception {
        w = GuiTestSupport.open(dir, "badge", false, true);
        GuiTestSupport.demoToTheEnd(w);
        onEdt(() -> {
            w.tabs().setSelectedIndex(w.tabs().indexOfTab("Trajectory"));
            return null;
        });
        assertThat(onEdt(() -> w.knobs().warningText())).isEmpty();
        onEdt(() -> {
            w.document().editKnob(Knobs.Knob.K, 0.85, false);
            return null;
        });
        assertThat(onEdt(() -> w.knobs().warningText())).contains("K 0.85 is outside the usual 0.3-0.8");
        assertThat(onEdt(() -> w.events().events())).anySatisfy(e -> {
            assertThat(e.level()).isEqualTo(EventLog.Level.WARNING);
            assertThat(e.text()).contains("K 0.85 is outside the usual 0.3-0.8");
        });
        // a walk of 1.2 km over 1658 steps at K 0.2 is a mean step outside 0.3-1.2 m
        onEdt(() -> {
            w.document().editKnob(Knobs.Knob.K, 0.2, false);
            return null;
        });
        assertThat(onEdt(() -> w.knobs().warningText()))
                .contains("a mean step of")
                .contains("outside the usual 0.3-1.2 m");
        onEdt(() -> {
            w.document().undo();
            w.document().undo();
            return null;
        });
        assertThat(onEdt(() -> w.knobs().warningText())).isEmpty();
        // control points that are not where the subject was: the fit moves K and the rotation far
        onEdt(() -> {
            var t = w.trajectoryView().trajectory();
            int a = t.count() / 4;
            int b = t.count() / 2;
            w.document().addControlPoint(ControlPoint.at(t.timeS()[a], t.east()[a] + 60, t.north()[a] - 40));
            w.document().addControlPoint(ControlPoint.at(t.timeS()[b], t.east()[b] - 30, t.north()[b] + 70));
            w.fitToControlPoints();
            return null;
        });
        assertThat(onEdt(() -> w.knobs().warningText()))
                .contains("the fit moves")
                .contains("check the control points");
        assertThat(onEdt(() -> w.status().level())).isEqualTo(EventLog.Level.WARNING);
        // undone, the fit's warning goes with it
        onEdt(() -> {
            w.document().undo();
            return null;
        });
        assertThat(onEdt(() -> w.knobs().warningText())).doesNotContain("the fit moves");
    }

    @Test
    void draggingSOnTheMapStillMovesTheStartAsOneUndoStep() throws Exception {
        w = GuiTestSupport.open(dir, "drags", false, true);
        GuiTestSupport.demoToTheEnd(w);
        onEdt(() -> {
            w.tabs().setSelectedIndex(w.tabs().indexOfTab("Trajectory"));
            return null;
        });
        GuiTestSupport.awaitSettled(w, "the Trajectory tab");
        Knobs before = onEdt(() -> w.document().knobs());
        FrameFixture f = new FrameFixture(w);
        try {
            javax.swing.JComponent canvas = onEdt(() -> w.trajectoryView().canvas());
            java.awt.geom.Point2D s = onEdt(() -> w.trajectoryView().screenOf(before.startEast(), before.startNorth()));
            GuiTestSupport.dragged(w, SessionDocument.Aspect.KNOBS, () -> {
                f.robot().pressMouse(canvas, new java.awt.Point((int) s.getX(), (int) s.getY()));
                f.robot().moveMouse(canvas, (int) s.getX() + 20, (int) s.getY() - 10);
                f.robot().moveMouse(canvas, (int) s.getX() + 40, (int) s.getY() - 20);
                f.robot().releaseMouseButtons();
            });
            await("the start moved", () -> w.document().knobs().startEast() > before.startEast() + 1, 5);
            assertThat(onEdt(() -> w.document().knobs().startNorth())).isGreaterThan(before.startNorth());
            onEdt(() -> {
                w.document().undo();
                return null;
            });
            assertThat(onEdt(() -> w.document().knobs())).isEqualTo(before);
        } finally {
            f.cleanUp();
            w = null;
        }
    }

    @Test
    void theMapMenuMarksTheMapShownAndHelpAboutListsTheLibraries() throws Exception {
        w = GuiTestSupport.open(dir, "menus", false, true);
        GuiTestSupport.demoToTheEnd(w);
        await("the stadium map", () -> w.trajectoryView().map() != null, 10);
        await("the map menu filled", () -> MainWindowGuiTest.find(menuPopup("Map"), "map.stadium") != null, 10);
        JRadioButtonMenuItem stadium =
                onEdt(() -> (JRadioButtonMenuItem) MainWindowGuiTest.find(menuPopup("Map"), "map.stadium"));
        JRadioButtonMenuItem none =
                onEdt(() -> (JRadioButtonMenuItem) MainWindowGuiTest.find(menuPopup("Map"), "map.none"));
        assertThat(onEdt(stadium::isSelected)).isTrue();
        assertThat(onEdt(none::isSelected)).isFalse();
        JRadioButtonMenuItem noneItem = none;
        onEdt(() -> {
            noneItem.doClick(0);
            return null;
        });
        await("no map", () -> w.trajectoryView().map() == null, 5);
        JRadioButtonMenuItem stadiumItem = stadium;
        assertThat(onEdt(noneItem::isSelected)).isTrue();
        assertThat(onEdt(stadiumItem::isSelected)).isFalse();
        onEdt(() -> {
            w.document().undo(); // the map choice is undoable: the mark follows
            return null;
        });
        await("the stadium again", () -> w.trajectoryView().map() != null, 10);
        assertThat(onEdt(stadiumItem::isSelected)).isTrue();
        // Help > About: the version and every bundled library with its licence
        onEdt(() -> {
            ((javax.swing.JMenuItem) MainWindowGuiTest.find(menuPopup("Help"), "aboutItem")).doClick(0);
            return null;
        });
        await("About", () -> w.help().about() != null && w.help().about().isShowing(), 5);
        javax.swing.JTable t = onEdt(() ->
                (javax.swing.JTable) MainWindowGuiTest.find(w.help().about().getContentPane(), "licenceTable"));
        assertThat(onEdt(t::getRowCount)).isEqualTo(HelpMenu.libraries().size());
        assertThat(onEdt(() -> ((javax.swing.JLabel)
                                MainWindowGuiTest.find(w.help().about().getContentPane(), "aboutVersion"))
                        .getText()))
                .startsWith("NetConsole ")
                .doesNotContain("${");
    }

    @Test
    void aHeaderRateNoNavMoteSamplesAtGetsABadgeAndALineInTheEventLog() throws Exception {
        java.io.ByteArrayOutputStream b = new java.io.ByteArrayOutputStream();
        for (Message m :
                SyntheticWalk.straight(20, 90, SyntheticWalk.Gait.normal(), 4).exfilWithCorruptedRate(0x8001, 1)) {
            b.writeBytes(TestFrames.frame(m));
        }
        w = GuiTestSupport.open(dir, "rate", false, false);
        GuiTestSupport.replayToTheEnd(w, b.toByteArray(), "rate.uart");
        String said = "the header's sample rate 301.36 Hz is not one a NavMote samples at (24-60 Hz), a corrupted"
                + " line: read at 30 Hz";
        assertThat(onEdt(() -> w.knobs().warningText())).contains(said);
        assertThat(onEdt(() -> w.events().events())).anySatisfy(e -> {
            assertThat(e.level()).isEqualTo(EventLog.Level.WARNING);
            assertThat(e.text()).contains("0x8001 session 1: " + said);
        });
        onEdt(() -> {
            w.tabs().setSelectedIndex(w.tabs().indexOfTab("Trajectory"));
            return null;
        });
        GuiTestSupport.awaitSettled(w, "the Trajectory tab");
        // no calibration walk: as process says, the field is not judged for disturbances (the body's iron turns with
        // it)
        assertThat(onEdt(() -> w.trajectoryView().trajectoryInfo()))
                .contains("compass uncalibrated (magnetic field not judged)");
        GuiTestSupport.png(w.getRootPane(), Path.of("target", "screenshots", "header-rate-badge.png"));
    }

    @Test
    void replayingRandomBytesSaysItIsNotACapture() throws Exception {
        byte[] junk = new byte[50_000];
        new Random(7).nextBytes(junk);
        for (int i = 0; i < junk.length; i++) {
            if (junk[i] == 0x7e) {
                junk[i] = 0x11;
            }
        }
        Path f = dir.resolve("random.bin");
        Files.write(f, junk);
        w = GuiTestSupport.open(dir, "random", false, false);
        onEdt(() -> {
            w.openCapture(f);
            return null;
        });
        await("the error", () -> w.status().message().startsWith("cannot open"), 15);
        assertThat(onEdt(() -> w.status().message())).contains("not a RelayMote capture or a NetConsole dump");
        assertThat(onEdt(() -> w.status().level())).isEqualTo(EventLog.Level.ERROR);
        assertThat(onEdt(() -> w.controller().sourceInfo().replay())).isNull();
    }

    /** The popup of the menu (or submenu) called {@code text}. EDT only. */
    private java.awt.Container menuPopup(String text) {
        for (int i = 0; i < w.getJMenuBar().getMenuCount(); i++) {
            javax.swing.JMenu m = w.getJMenuBar().getMenu(i);
            if (m.getText().equals(text)) {
                return m.getPopupMenu();
            }
            for (int j = 0; j < m.getItemCount(); j++) {
                if (m.getItem(j) instanceof javax.swing.JMenu sub
                        && sub.getText().equals(text)) {
                    return sub.getPopupMenu();
                }
            }
        }
        throw new AssertionError("no menu " + text);
    }
}
