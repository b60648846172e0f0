package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import javax.swing.SwingUtilities;
import org.jfree.chart.axis.ValueAxis;
import org.jfree.data.Range;
import org.junit.jupiter.api.Test;
import org.netconsole.app.session.SessionAnalysis;
import org.netconsole.app.session.SessionAnalysisTest;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.step.Extremum;
import org.netconsole.toolkit.EdtWatchdog;

/** The Plots tab on the demo: opens on the first steps after the calibration walk, zooms out to all. */
@org.junit.jupiter.api.extension.ExtendWith(EdtWatchdog.class)
class PlotsViewTest {
    @Test
    void opensOnTheFirstStepsAfterTheCalibrationWalkAndZoomsOutToEverything() throws Exception {
        SessionAnalysisTest.feedTheDemo();
        SessionKey key = SessionAnalysisTest.demo.sessions().get(0).key();
        SessionAnalysis a = SessionAnalysis.prepare(
                SessionAnalysisTest.messages, key, DetectorSettings.DEFAULTS, p -> {}, () -> false);
        PlotsView v = EdtWatchdog.exempt("building the view", () -> {
            PlotsView view = new PlotsView();
            view.setSize(900, 700);
            layout(view);
            return view;
        });
        SwingUtilities.invokeAndWait(() -> {
            v.setAnalysis(a);
            v.setTrajectory(a.compute(a.defaults()), a.prepared().table().stops(), a.calibration(a.defaults()));
            double calEnd = a.prepared().calibrationSpanS().orElseThrow().toS();
            Range w = v.visibleTime();
            assertThat(w.getLowerBound()).isEqualTo(calEnd);
            assertThat(w.getLength()).isCloseTo(PlotsView.FIRST_WINDOW_S, org.assertj.core.data.Offset.offset(1e-9));
            // the a_z axis spans the accepted extrema of the window, not the whole session's
            List<Extremum> shown = a.candidates().stream()
                    .filter(a::isAccepted)
                    .filter(e -> w.contains(e.tick() / a.sampleRateHz()))
                    .toList();
            assertThat(shown).hasSizeGreaterThan(20);
            ValueAxis az = v.azPlotForTest().getRangeAxis();
            for (Extremum e : shown) {
                assertThat(az.getRange().contains(e.az()))
                        .as("a_z %.2f in %s", e.az(), az.getRange())
                        .isTrue();
            }
            assertThat(v.extremaLineVisible()).isTrue();
            v.showWholeSession();
            Range all = v.visibleTime();
            double last = a.candidates().get(a.candidates().size() - 1).tick() / a.sampleRateHz();
            assertThat(all.contains(last)).isTrue();
            assertThat(all.contains(a.candidates().get(0).tick() / a.sampleRateHz()))
                    .isTrue();
            assertThat(v.extremaLineVisible())
                    .as("a whole session is too dense for the line")
                    .isFalse();
            // the same session grown keeps the operator's zoom
            v.setAnalysis(a);
            assertThat(v.visibleTime()).isEqualTo(all);
        });
    }

    @Test
    void theHeadingPlotShadesTheMagneticallyDisturbedStretchesAndShowsTheBridgedHeadings() throws Exception {
        SessionAnalysisTest.feedTheDemo();
        SessionKey key = SessionAnalysisTest.demo.sessions().get(0).key();
        SessionAnalysis a = SessionAnalysis.prepare(
                SessionAnalysisTest.messages, key, DetectorSettings.DEFAULTS, p -> {}, () -> false);
        PlotsView v = EdtWatchdog.exempt("building the view", () -> {
            PlotsView view = new PlotsView();
            view.setSize(900, 700);
            layout(view);
            return view;
        });
        SwingUtilities.invokeAndWait(() -> {
            v.setAnalysis(a);
            var t = a.compute(a.defaults());
            v.setTrajectory(t, a.prepared().table().stops(), a.calibration(a.defaults()));
            assertThat(v.disturbanceShading())
                    .as("the demo's stadium has no steel")
                    .isEmpty();
            // steps 300-311 disturbed, 305-311 of them bridged
            int n = t.count();
            boolean[] d = new boolean[n];
            boolean[] b = new boolean[n];
            for (int i = 300; i <= 311; i++) {
                d[i] = true;
                b[i] = i >= 305;
            }
            var dt = new org.netconsole.core.trajectory.Trajectory(
                    n,
                    t.timeS(),
                    t.east(),
                    t.north(),
                    t.headingDeg(),
                    t.lengthM(),
                    t.interpolated(),
                    t.startEast(),
                    t.startNorth(),
                    t.distanceM(),
                    d,
                    b);
            v.setTrajectory(dt, a.prepared().table().stops(), a.calibration(a.defaults()));
            List<double[]> shaded = v.disturbanceShading();
            assertThat(shaded).hasSize(1);
            assertThat(shaded.get(0)[0]).isLessThan(t.timeS()[300]).isGreaterThanOrEqualTo(t.timeS()[299]);
            assertThat(shaded.get(0)[1]).isEqualTo(t.timeS()[311]);
            // an inferred step among them is drawn as interpolated, not bridged
            long bridgedReceived = java.util.stream.IntStream.rangeClosed(305, 311)
                    .filter(i -> !t.interpolated()[i])
                    .count();
            assertThat(bridgedReceived).isGreaterThanOrEqualTo(5);
            assertThat(v.headingSeriesCount("heading (bridged)")).isEqualTo((int) bridgedReceived);
            // and gone again with an undisturbed walk
            v.setTrajectory(t, a.prepared().table().stops(), a.calibration(a.defaults()));
            assertThat(v.disturbanceShading()).isEmpty();
            assertThat(v.headingSeriesCount("heading (bridged)")).isZero();
        });
    }

    private static void layout(java.awt.Container c) {
        c.doLayout();
        for (java.awt.Component k : c.getComponents()) {
            if (k instanceof java.awt.Container kc) {
                layout(kc);
            }
        }
    }
}
