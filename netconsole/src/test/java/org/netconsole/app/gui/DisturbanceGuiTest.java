package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.netconsole.app.gui.GuiTestSupport.await;
import static org.netconsole.app.gui.GuiTestSupport.onEdt;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.session.Settings;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.core.wire.Dialect;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.MagneticDisturbances;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.toolkit.EdtWatchdog;
import org.netconsole.toolkit.LookAndFeel;

/**
 * A building walk past strong steel, replayed in the window: the disturbed stretches shaded on the
 * Trajectory and on the heading plot, bridged steps drawn apart; PNGs of both at 1600 x 1000 and
 * 1366 x 768, light and dark, in target/screenshots/ (look at them).
 */
@org.junit.jupiter.api.extension.ExtendWith(EdtWatchdog.class)
class DisturbanceGuiTest {
    @TempDir
    Path dir;

    @Test
    void aDisturbedBuildingWalkIsShadedOnTheMapAndTheHeadingPlot() throws Exception {
        GuiTestSupport.assumeDisplay();
        Path capture = dir.resolve("building-steel.uart");
        Files.write(
                capture,
                FieldTest.run(
                                ScenarioSpec.building(),
                                3,
                                LossProfile.FIELD,
                                Dialect.TINYOS1,
                                MagneticDisturbances.STRONG)
                        .relayCapture());
        for (int[] size : new int[][] {{1600, 1000}, {1366, 768}}) {
            for (boolean dark : new boolean[] {false, true}) {
                shoot(capture, size[0], size[1], dark);
            }
        }
    }

    private void shoot(Path capture, int width, int height, boolean dark) throws Exception {
        Settings s = GuiTestSupport.freshSettings("disturbed");
        s.setDark(dark);
        s.setMap("building");
        // building and first painting the window, as GuiTestSupport.open: not timed by the watchdog
        MainWindow w = EdtWatchdog.exempt("building the window", () -> {
            LookAndFeel.install(dark);
            MainWindow m = new MainWindow(new MainWindow.Options(dir, s, null, false));
            m.setSize(width, height);
            m.setVisible(true);
            m.validate();
            m.getRootPane().paintImmediately(m.getRootPane().getBounds());
            return m;
        });
        onEdt(() -> {
            w.start();
            w.openCapture(capture);
            return null;
        });
        try {
            await("the replay", () -> w.controller().sourceInfo().replay() != null, 20);
            onEdt(() -> {
                w.controller().sourceInfo().replay().setSpeed(org.netconsole.link.replay.ReplaySource.FULL_SPEED);
                return null;
            });
            await(
                    "the end of the replay",
                    () -> w.controller().sourceInfo().replay().atEnd()
                            && !w.snapshot().sessions().isEmpty(),
                    30);
            onEdt(() -> {
                w.reconstruct(w.snapshot().sessions().get(0).key());
                return null;
            });
            await(
                    "the whole session reconstructed",
                    () -> w.analysis() != null
                            && w.analysis().prepared().lines().size()
                                    == w.snapshot().sessions().get(0).received()
                            && w.trajectoryView().trajectory() != null
                            && w.trajectoryView().trajectory().count()
                                    == w.analysis().prepared().table().size(),
                    30);
            Trajectory t = onEdt(() -> w.trajectoryView().trajectory());
            assertThat(t.disturbedCount()).as("steel along the corridor").isGreaterThan(10);
            assertThat(t.bridgedCount()).as("some of it walked straight").isGreaterThan(0);
            assertThat(onEdt(() -> w.trajectoryView().trajectoryInfo())).contains("magnetically disturbed");
            String tag = (dark ? "-dark" : "-light") + "-" + width + "x" + height;
            onEdt(() -> {
                w.tabs().setSelectedIndex(w.tabs().indexOfTab("Trajectory"));
                return null;
            });
            GuiTestSupport.awaitSettled(w, "the Trajectory tab");
            GuiTestSupport.png(
                    w.getRootPane(), Path.of("target", "screenshots", "trajectory-disturbed" + tag + ".png"));
            // the heading plot around the first disturbed stretches
            double first = firstDisturbedS(t);
            onEdt(() -> {
                w.tabs().setSelectedIndex(w.tabs().indexOfTab("Plots"));
                w.plotsView().showTime(first - 8, first + 32);
                return null;
            });
            await(
                    "the disturbance shading on the plots",
                    () -> !w.plotsView().disturbanceShading().isEmpty(),
                    10);
            GuiTestSupport.awaitSettled(w, "the Plots tab");
            GuiTestSupport.png(w.getRootPane(), Path.of("target", "screenshots", "plots-disturbed" + tag + ".png"));
        } finally {
            onEdt(() -> {
                w.dispose();
                return null;
            });
        }
    }

    private static double firstDisturbedS(Trajectory t) {
        for (int i = 0; i < t.count(); i++) {
            if (t.disturbed()[i]) {
                return t.timeS()[i];
            }
        }
        return 0;
    }
}
