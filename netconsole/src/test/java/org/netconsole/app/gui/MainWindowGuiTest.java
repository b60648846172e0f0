package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.netconsole.app.gui.GuiTestSupport.await;
import static org.netconsole.app.gui.GuiTestSupport.onEdt;

import javax.swing.JTable;
import org.assertj.swing.fixture.FrameFixture;
import org.junit.jupiter.api.Test;
import org.netconsole.app.session.Knobs;
import org.netconsole.app.session.SessionAnalysis;
import org.netconsole.link.replay.CaptureTimeline;
import org.netconsole.link.replay.ReplaySource;

/** Drives the real window under a display: replay a capture and see the network and sessions appear. */
class MainWindowGuiTest extends WindowTest {

    /** The demo replayed to its end, the Trajectory tab shown ({@link #w}, closed after each test). */
    MainWindow demoOnTheTrajectoryTab(String name) throws Exception {
        w = GuiTestSupport.open(dir, name, false, true);
        GuiTestSupport.demoToTheEnd(w);
        onEdt(() -> {
            w.tabs().setSelectedIndex(3);
            return null;
        });
        GuiTestSupport.awaitSettled(w, "the Trajectory tab");
        return w;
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
        await(
                "the session",
                () -> !w.snapshot().sessions().isEmpty()
                        && w.snapshot().sessions().get(0).received() == 144 - 16,
                10);
        JTable nodeTable = onEdt(() -> (JTable) find(w, "nodeTable"));
        assertThat(onEdt(nodeTable::getRowCount)).isEqualTo(13);
        JTable packets = onEdt(() -> (JTable) find(w, "packetTable"));
        await(
                "packet rows",
                () -> packets.getRowCount() == w.snapshot().packets().size(),
                5);
        assertThat(onEdt(() -> w.snapshot().sessions().get(0).missing().toString()))
                .contains("40", "55");
    }

    @Test
    void theDemoOpensAndMovingTheKSliderChangesTheTrajectoryLengthAndUndoRestoresIt() throws Exception {
        w = demoOnTheTrajectoryTab("kslider");
        assertThat(onEdt(() -> w.snapshot().network().nodes().size())).isGreaterThan(3);
        double before = onEdt(() -> w.trajectoryView().trajectory().distanceM());
        assertThat(before).isPositive();
        FrameFixture f = new FrameFixture(w);
        try {
            javax.swing.JSlider k = f.slider("slider.K").target();
            int from = onEdt(k::getValue);
            f.slider("slider.K").slideTo(Math.min(k.getMaximum(), from + 500)); // drives the real slider
            await("K applied", () -> w.document().knobs().k() > 0.55, 5);
            double kNew = onEdt(() -> w.document().knobs().k());
            double after = onEdt(() -> w.trajectoryView().trajectory().distanceM());
            // L = K * (Amax - Amin)^(1/4): the distance scales with K exactly
            assertThat(after / before).isCloseTo(kNew / 0.55, org.assertj.core.data.Offset.offset(1e-9));
            f.button("undo").click();
            await("undo", () -> w.document().knobs().k() == 0.55, 5);
            assertThat(onEdt(() -> w.trajectoryView().trajectory().distanceM())).isEqualTo(before);
        } finally {
            f.cleanUp();
            w = null;
        }
    }

    @Test
    void draggingTwoControlPointsAndFitBringsAMisturnedWalkBack() throws Exception {
        w = demoOnTheTrajectoryTab("fit");
        // where the walk is with the computed knobs at two times: the "truth" the operator knows
        double[][] truth = onEdt(() -> {
            var t = w.analysis().compute(w.document().knobs());
            int a = t.count() / 4;
            int b = 3 * t.count() / 4;
            return new double[][] {{t.east()[a], t.north()[a], t.timeS()[a]}, {t.east()[b], t.north()[b], t.timeS()[b]}
            };
        });
        Knobs good = onEdt(() -> w.document().knobs());
        // the operator's knobs drift: 15 degrees of rotation and K too large
        onEdt(() -> {
            w.document().editKnobs("drift", good.with(Knobs.Knob.ROTATION, 15).with(Knobs.Knob.K, 0.60), false);
            return null;
        });
        // K 0.60 prepares the session again: the offsets nobody turned take that K's computed values
        await("the drifted K prepared", () -> onEdt(() -> w.analysis().speedK() == 0.60 && w.sessionsSettled()), 30);
        Knobs drift = onEdt(() -> w.document().knobs());
        assertThat(drift)
                .isEqualTo(good.with(Knobs.Knob.ROTATION, 15)
                        .with(Knobs.Knob.K, 0.60)
                        .with(Knobs.Knob.X_OFF, drift.xOff())
                        .with(Knobs.Knob.Y_OFF, drift.yOff()));
        await(
                "the drifted walk drawn",
                () -> w.trajectoryView().trajectory().distanceM()
                        == w.analysis().compute(drift).distanceM(),
                5);
        GuiTestSupport.awaitSettled(w, "the drifted walk");
        FrameFixture f = new FrameFixture(w);
        try {
            f.toggleButton("controlPointTool").click();
            javax.swing.JComponent canvas = onEdt(() -> w.trajectoryView().canvas());
            for (int i = 0; i < truth.length; i++) {
                double[] p = truth[i];
                int placed = i + 1;
                java.awt.geom.Point2D from = onEdt(() -> {
                    var t = w.trajectoryView().trajectory();
                    var pos = TrajectoryPainter.positionAt(t, p[2]);
                    return w.trajectoryView().screenOf(pos.getX(), pos.getY());
                });
                java.awt.geom.Point2D to = onEdt(() -> w.trajectoryView().screenOf(p[0], p[1]));
                f.robot().pressMouse(canvas, new java.awt.Point((int) from.getX(), (int) from.getY()));
                f.robot().moveMouse(canvas, (int) ((from.getX() + to.getX()) / 2), (int)
                        ((from.getY() + to.getY()) / 2));
                f.robot().moveMouse(canvas, (int) to.getX(), (int) to.getY());
                f.robot().releaseMouseButtons();
                // the next drag only after this one's point is placed: X delivers the events late under load
                await(
                        "control point " + placed,
                        () -> w.trajectoryView().controlPoints().size() == placed,
                        5);
            }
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
            assertThat(onEdt(() -> w.trajectoryView().controlPoints().get(2).timeS()))
                    .isZero();
            double startEast = onEdt(() -> w.document().knobs().startEast());
            f.button("fit").click();
            Knobs fitted = onEdt(() -> w.document().knobs());
            // pixel-precision clicks over a ~200 m walk: a few tenths of a degree, a few per cent of K
            assertThat(fitted.rotationDeg()).isCloseTo(0, org.assertj.core.data.Offset.offset(2.0));
            assertThat(fitted.k()).isCloseTo(good.k(), org.assertj.core.data.Offset.offset(0.03));
            // the start mark was placed where the start already was (to a pixel): the fit keeps it there
            assertThat(fitted.startEast()).isCloseTo(startEast, org.assertj.core.data.Offset.offset(1.0));
            f.button("undo").click();
            assertThat(onEdt(() -> w.document().knobs().rotationDeg())).isEqualTo(15.0);
            // the same points with the loop closed: Fit fits the knobs to the closed walk, and the residuals
            // drawn beside the points are those of the closed walk after the fit
            f.toggleButton("closeLoop").click();
            await("the loop closed", () -> w.trajectoryView().loopMark() != null, 5);
            var expected = onEdt(() ->
                    w.analysis().fit(w.document().knobs(), w.trajectoryView().controlPoints()));
            assertThat(expected.closure()).isNotNull();
            Knobs beforeFit = onEdt(() -> w.document().knobs());
            f.button("fit").click();
            Knobs closedFit = onEdt(() -> w.document().knobs());
            assertThat(closedFit.loopClosed()).isTrue();
            assertThat(closedFit.rotationDeg()).isCloseTo(0, org.assertj.core.data.Offset.offset(2.0));
            // the fit's K prepares the session again; the offsets the operator never turned follow it
            await("the fit's K prepared", () -> onEdt(w::sessionsSettled), 30);
            Knobs computed = onEdt(() -> w.document().defaults());
            assertThat(closedFit.with(Knobs.Knob.X_OFF, computed.xOff()).with(Knobs.Knob.Y_OFF, computed.yOff()))
                    .isEqualTo(SessionAnalysis.fitted(beforeFit, expected)
                            .with(Knobs.Knob.X_OFF, computed.xOff())
                            .with(Knobs.Knob.Y_OFF, computed.yOff()));
            assertThat(onEdt(() -> w.document().knobs()))
                    .isEqualTo(
                            closedFit.with(Knobs.Knob.X_OFF, computed.xOff()).with(Knobs.Knob.Y_OFF, computed.yOff()));
            double[] shown = onEdt(() -> w.trajectoryView().residualsM());
            assertThat(shown).hasSize(3);
            for (int i = 0; i < 3; i++) {
                // the closed walk's (the open one's are metres off); prepared again for the fit's K, its headings
                // moved by hundredths of a degree: the points 0.03-0.05 m on main's demo walk, 0.02-0.11 m since the
                // simulator's gait initiation moves the body before each bout's first heel strike (branch ends13)
                assertThat(shown[i])
                        .isCloseTo(expected.residuals().get(i).errorM(), org.assertj.core.data.Offset.offset(0.15));
            }
            double[] end = drawn();
            assertThat(gap(end)).isLessThan(1e-9);
            assertThat(f.label("status.message").text()).contains("on the closed walk");
            // undo takes the fit back, then the closure
            f.button("undo").click();
            assertThat(onEdt(() -> w.document().knobs().rotationDeg())).isEqualTo(15.0);
            assertThat(onEdt(() -> w.document().knobs().loopClosed())).isTrue();
            f.button("undo").click();
            assertThat(onEdt(() -> w.document().knobs().loopClosed())).isFalse();
        } finally {
            f.cleanUp();
            w = null;
        }
    }

    /** The drawn walk's end, start and distance: {endE, endN, startE, startN, distance}. */
    private double[] drawn() throws Exception {
        return onEdt(() -> {
            var t = w.trajectoryView().trajectory();
            return new double[] {t.endEast(), t.endNorth(), t.startEast(), t.startNorth(), t.distanceM()};
        });
    }

    private static double gap(double[] d) {
        return Math.hypot(d[0] - d[2], d[1] - d[3]);
    }

    @Test
    void closeLoopClosesTheDrawnWalkShowsTheMisclosureAndUndoRedoTakeItInOrderWithKnobEdits() throws Exception {
        w = demoOnTheTrajectoryTab("loop");
        double[] open = drawn();
        double misclosure = gap(open);
        // three simulated laps with compass and step-length error do not end exactly at the start
        assertThat(misclosure).isGreaterThan(0.1);
        FrameFixture f = new FrameFixture(w);
        try {
            assertThat(onEdt(() -> w.trajectoryView().loopMark())).isNull();
            f.label("loopReadout")
                    .requireText(java.util.regex.Pattern.compile(
                            ".*loop open: the walk ends " + String.format("%.2f", misclosure) + " m.*"));
            f.toggleButton("closeLoop").click();
            await("the loop closed", () -> w.trajectoryView().loopMark() != null, 5);
            double[] closed = drawn();
            assertThat(gap(closed)).isLessThan(1e-9); // the drawn walk ends where it started
            assertThat(closed[4]).isNotEqualTo(open[4]); // and it is another walk than the open one
            TrajectoryPainter.LoopMark mark = onEdt(() -> w.trajectoryView().loopMark());
            assertThat(mark.misclosureM()).isCloseTo(misclosure, org.assertj.core.data.Offset.offset(1e-9));
            assertThat(mark.openEndEast()).isEqualTo(open[0]);
            assertThat(mark.openEndNorth()).isEqualTo(open[1]);
            String shown = String.format("%.2f m", misclosure);
            f.label("loopReadout")
                    .requireText(java.util.regex.Pattern.compile(
                            ".*loop closed: <b>" + shown + "</b> misclosure removed.*"));
            assertThat(f.label("status.message").text()).startsWith("loop closed: " + shown + " misclosure removed");
            assertThat(onEdt(() -> w.trajectoryView().trajectoryInfo()))
                    .contains("loop closed: " + shown + " misclosure removed");
            f.toggleButton("closeLoop").requireSelected();
            assertThat(onEdt(() -> w.document().knobs().loopClosed())).isTrue();
            // a knob change keeps the walk closed; the misclosure it removes scales with K (a similarity about the
            // start)
            javax.swing.JSlider k = f.slider("slider.K").target();
            f.slider("slider.K").slideTo(Math.min(k.getMaximum(), onEdt(k::getValue) + 400));
            await("K applied", () -> w.document().knobs().k() > 0.55, 5);
            double kNew = onEdt(() -> w.document().knobs().k());
            assertThat(gap(drawn())).isLessThan(1e-9);
            // at once a similarity about the start; then prepared again for the new K (its turns' centripetal
            // correction), the headings move by hundredths of a degree and the walk stays closed
            await("K prepared", () -> onEdt(w::sessionsSettled), 30);
            assertThat(onEdt(() -> w.analysis().speedK())).isEqualTo(kNew);
            assertThat(gap(drawn())).isLessThan(1e-9);
            double misclosureNew = onEdt(() -> w.trajectoryView().loopMark().misclosureM());
            assertThat(misclosureNew)
                    .isEqualTo(onEdt(() ->
                            w.analysis().walk(w.document().knobs()).closure().misclosureM()));
            // undo takes the K move back first, the walk still closed ...
            f.button("undo").click();
            await("undo of K", () -> w.document().knobs().k() == 0.55, 5);
            await("K 0.55 prepared", () -> onEdt(w::sessionsSettled), 30);
            assertThat(gap(drawn())).isLessThan(1e-9);
            assertThat(drawn()[4]).isEqualTo(closed[4]);
            // ... then the closure: the open walk exactly as it was
            f.button("undo").click();
            await("undo of the closure", () -> w.trajectoryView().loopMark() == null, 5);
            assertThat(drawn()).containsExactly(open);
            f.toggleButton("closeLoop").requireNotSelected();
            assertThat(f.label("status.message").text()).startsWith("loop open");
            // redo closes it again, redo once more brings the K move back on the closed walk
            f.button("redo").click();
            await("redo of the closure", () -> w.trajectoryView().loopMark() != null, 5);
            assertThat(drawn()).containsExactly(closed);
            f.toggleButton("closeLoop").requireSelected();
            f.button("redo").click();
            await("redo of K", () -> w.document().knobs().k() == kNew, 5);
            await("K prepared again", () -> onEdt(w::sessionsSettled), 30);
            assertThat(gap(drawn())).isLessThan(1e-9);
            // Edit > Close loop is the same constraint (and undoable like the toggle)
            f.menuItemWithPath("Edit", "Close loop").click();
            await("opened from the menu", () -> !w.document().knobs().loopClosed(), 5);
            assertThat(gap(drawn())).isCloseTo(misclosureNew, org.assertj.core.data.Offset.offset(1e-6));
            f.button("undo").click();
            await("undo of the menu's edit", () -> w.document().knobs().loopClosed(), 5);
            // the export writes the walk drawn: closed
            var track = onEdt(() -> w.exportTrack());
            var last = track.points().get(track.points().size() - 1);
            assertThat(Math.hypot(last.east() - open[2], last.north() - open[3]))
                    .isLessThan(1e-9);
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
