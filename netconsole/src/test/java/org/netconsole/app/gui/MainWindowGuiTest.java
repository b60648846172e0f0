package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.netconsole.app.gui.GuiTestSupport.await;
import static org.netconsole.app.gui.GuiTestSupport.onEdt;

import java.nio.file.Path;
import javax.swing.JTable;
import org.assertj.swing.fixture.FrameFixture;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.replay.CaptureTimeline;
import org.netconsole.app.replay.ReplaySource;

/** Drives the real window under a display: replay a capture and see the network and sessions appear. */
class MainWindowGuiTest {
    @TempDir
    Path dir;
    MainWindow w;

    @BeforeEach
    void display() {
        GuiTestSupport.assumeDisplay();
    }

    @AfterEach
    void close() throws Exception {
        if (w != null) {
            onEdt(() -> {
                w.dispose();
                return null;
            });
        }
    }

    @Test
    void replayingACaptureMakesNodesAndTheSessionAppear() throws Exception {
        w = GuiTestSupport.open(dir, "replay", false);
        byte[] capture = FieldCapture.build(12, 40, 55);
        onEdt(() -> {
            w.replay(new CaptureTimeline("field.uart", capture, 57600, 1_700_000_000_000_000L), "file:field.uart");
            return null;
        });
        // 1x replay at 57600 baud: nodes show up as their telemetry arrives, well before the end
        await("first nodes", () -> w.snapshot().network().nodes().size() >= 3, 10);
        onEdt(() -> {
            w.controller().sourceInfo().replay().setSpeed(ReplaySource.FULL_SPEED);
            return null;
        });
        await("all 13 nodes", () -> w.snapshot().network().nodes().size() == 13, 10);
        await("the session", () -> !w.snapshot().sessions().isEmpty()
                && w.snapshot().sessions().get(0).received() == 144 - 16, 10);
        JTable nodeTable = onEdt(() -> (JTable) find(w, "nodeTable"));
        assertThat(onEdt(nodeTable::getRowCount)).isEqualTo(13);
        JTable packets = onEdt(() -> (JTable) find(w, "packetTable"));
        await("packet rows", () -> packets.getRowCount() == w.snapshot().packets().size(), 5);
        assertThat(onEdt(() -> w.snapshot().sessions().get(0).missing().toString())).contains("40", "55");
    }

    @Test
    void theDemoOpensAndMovingTheKSliderChangesTheTrajectoryLengthAndUndoRestoresIt() throws Exception {
        w = GuiTestSupport.open(dir, "kslider", false, true);
        GuiTestSupport.demoToTheEnd(w);
        onEdt(() -> {
            w.tabs().setSelectedIndex(3);
            return null;
        });
        assertThat(onEdt(() -> w.snapshot().network().nodes().size())).isGreaterThan(3);
        double before = onEdt(() -> w.trajectoryView().trajectory().distanceM());
        assertThat(before).isPositive();
        FrameFixture f = new FrameFixture(w);
        try {
            javax.swing.JSlider k = f.slider("slider.K").target();
            int from = onEdt(k::getValue);
            f.slider("slider.K").slideTo(Math.min(k.getMaximum(), from + 500)); // drives the real slider
            await("K applied", () -> w.knobs().knobs().k() > 0.55, 5);
            double kNew = onEdt(() -> w.knobs().knobs().k());
            double after = onEdt(() -> w.trajectoryView().trajectory().distanceM());
            // L = K * (Amax - Amin)^(1/4): the distance scales with K exactly
            assertThat(after / before).isCloseTo(kNew / 0.55, org.assertj.core.data.Offset.offset(1e-9));
            f.button("undo").click();
            await("undo", () -> w.knobs().knobs().k() == 0.55, 5);
            assertThat(onEdt(() -> w.trajectoryView().trajectory().distanceM())).isEqualTo(before);
        } finally {
            f.cleanUp();
            w = null;
        }
    }

    @Test
    void draggingTwoControlPointsAndFitBringsAMisturnedWalkBack() throws Exception {
        w = GuiTestSupport.open(dir, "fit", false, true);
        GuiTestSupport.demoToTheEnd(w);
        onEdt(() -> {
            w.tabs().setSelectedIndex(3);
            return null;
        });
        Thread.sleep(300);
        // where the walk is with the computed knobs at two times: the "truth" the operator knows
        double[][] truth = onEdt(() -> {
            var t = w.analysis().compute(w.knobs().knobs());
            int a = t.count() / 4;
            int b = 3 * t.count() / 4;
            return new double[][] {{t.east()[a], t.north()[a], t.timeS()[a]}, {t.east()[b], t.north()[b], t.timeS()[b]}};
        });
        Knobs good = onEdt(() -> w.knobs().knobs());
        // the operator's knobs drift: 15 degrees of rotation and K too large
        onEdt(() -> {
            w.knobs().apply("drift", good.with(Knobs.Knob.ROTATION, 15).with(Knobs.Knob.K, 0.60));
            return null;
        });
        Thread.sleep(200);
        FrameFixture f = new FrameFixture(w);
        try {
            f.toggleButton("controlPointTool").click();
            javax.swing.JComponent canvas = onEdt(() -> w.trajectoryView().canvas());
            for (double[] p : truth) {
                java.awt.geom.Point2D from = onEdt(() -> {
                    var t = w.trajectoryView().trajectory();
                    var pos = TrajectoryPainter.positionAt(t, p[2]);
                    return w.trajectoryView().screenOf(pos.getX(), pos.getY());
                });
                java.awt.geom.Point2D to = onEdt(() -> w.trajectoryView().screenOf(p[0], p[1]));
                f.robot().pressMouse(canvas, new java.awt.Point((int) from.getX(), (int) from.getY()));
                f.robot().moveMouse(canvas, (int) ((from.getX() + to.getX()) / 2), (int) ((from.getY() + to.getY()) / 2));
                f.robot().moveMouse(canvas, (int) to.getX(), (int) to.getY());
                f.robot().releaseMouseButtons();
            }
            await("two control points", () -> w.trajectoryView().controlPoints().size() == 2, 5);
            // and the start mark: a drag from the start marker is a control point before the first step
            java.awt.geom.Point2D mark = onEdt(() -> {
                var t = w.trajectoryView().trajectory();
                return w.trajectoryView().screenOf(t.startEast(), t.startNorth());
            });
            f.robot().pressMouse(canvas, new java.awt.Point((int) mark.getX(), (int) mark.getY()));
            f.robot().moveMouse(canvas, (int) mark.getX() + 3, (int) mark.getY() + 3);
            f.robot().moveMouse(canvas, (int) mark.getX(), (int) mark.getY());
            f.robot().releaseMouseButtons();
            await("the start mark", () -> w.trajectoryView().controlPoints().size() == 3, 5);
            assertThat(onEdt(() -> w.trajectoryView().controlPoints().get(2).timeS())).isZero();
            double startEast = onEdt(() -> w.knobs().knobs().startEast());
            f.button("fit").click();
            Knobs fitted = onEdt(() -> w.knobs().knobs());
            // pixel-precision clicks over a ~200 m walk: a few tenths of a degree, a few per cent of K
            assertThat(fitted.rotationDeg()).isCloseTo(0, org.assertj.core.data.Offset.offset(2.0));
            assertThat(fitted.k()).isCloseTo(good.k(), org.assertj.core.data.Offset.offset(0.03));
            // the start mark was placed where the start already was (to a pixel): the fit keeps it there
            assertThat(fitted.startEast()).isCloseTo(startEast, org.assertj.core.data.Offset.offset(1.0));
            f.button("undo").click();
            assertThat(onEdt(() -> w.knobs().knobs().rotationDeg())).isEqualTo(15.0);
        } finally {
            f.cleanUp();
            w = null;
        }
    }

    static java.awt.Component find(java.awt.Container c, String name) {
        for (java.awt.Component k : c.getComponents()) {
            if (name.equals(k.getName())) {
                return k;
            }
            if (k instanceof java.awt.Container cc) {
                java.awt.Component f = find(cc, name);
                if (f != null) {
                    return f;
                }
            }
        }
        if (c instanceof javax.swing.JFrame f) {
            return find(f.getContentPane(), name);
        }
        return null;
    }
}
