package org.netconsole.bench;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.netconsole.app.gui.MapBackdrop;
import org.netconsole.app.gui.TrajectoryPainter;
import org.netconsole.app.session.Knobs;
import org.netconsole.app.session.SessionAnalysis;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.maps.GeoMap;
import org.netconsole.maps.MapDefinition;
import org.netconsole.maps.PixelPoint;
import org.netconsole.maps.PixelTransform;
import org.netconsole.toolkit.Palette;
import org.netconsole.toolkit.Viewport;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

/**
 * What one knob move costs the operator (issue 4: <= 16 ms from a change to the repaint for a
 * 2-hour session): steps 3-6 re-run into the analysis' reused buffer, then the Trajectory view's
 * painter draws the whole view (map layer from its cache, trajectory, stops, markers, scale bar)
 * into a 1200 x 800 image, as the EDT does on a repaint. 25 000 steps is a 2-hour session at up to
 * 3.5 steps/s (the dr benchmark's figure). Each invocation moves K, Xoff and the rotation, as a
 * dragged slider does.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
@Fork(value = 1, jvmArgsAppend = "-Djava.awt.headless=true")
public class KnobRepaintBenchmark {
    @Param("25000")
    public int steps;

    /** "none", or the side in pixels of a synthetic map image under the trajectory. */
    @Param({"none", "4096"})
    public String map;

    private SessionAnalysis analysis;
    private final BufferedImage screen = new BufferedImage(1200, 800, BufferedImage.TYPE_INT_RGB);
    private Viewport vp;
    private MapBackdrop backdrop;
    private Knobs base;
    private int tick;

    @Setup(Level.Trial)
    public void prepare() {
        List<org.netconsole.core.msg.Message.Exfil> exfil = SyntheticSession.exfil(steps, 0.02, 0.05, 3);
        analysis = SessionAnalysis.prepare(
                exfil, new SessionKey(0x8001, 1), DetectorSettings.DEFAULTS, p -> {}, () -> false);
        base = analysis.defaults();
        Trajectory t = analysis.compute(base);
        vp = Viewport.fit(TrajectoryPainter.bounds(t), screen.getWidth(), screen.getHeight(), 40);
        if (!map.equals("none")) {
            int side = Integer.parseInt(map);
            BufferedImage img = new BufferedImage(side, side, BufferedImage.TYPE_INT_RGB);
            Graphics2D g = img.createGraphics();
            for (int y = 0; y < side; y += 64) {
                for (int x = 0; x < side; x += 64) {
                    g.setColor(new Color(0x808080 ^ ((x * 31 + y * 17) & 0x3F3F3F)));
                    g.fillRect(x, y, 64, 64);
                }
            }
            g.dispose();
            var b = TrajectoryPainter.bounds(t);
            double mpp = Math.max(b.getWidth(), b.getHeight()) * 1.2 / side;
            PixelTransform tr = PixelTransform.similarity(
                    new PixelPoint(side / 2.0 - b.getCenterX() / mpp, side / 2.0 + b.getCenterY() / mpp), mpp, 0);
            backdrop = new MapBackdrop(new GeoMap(
                    new MapDefinition("bench", "bench", "", "bench.png", side, side, tr, null, List.of(), List.of()),
                    img,
                    false));
        }
        System.out.println("\nsteps: " + t.count() + " (" + t.interpolatedCount() + " interpolated), "
                + Math.round(t.distanceM()) + " m");
    }

    /** While a slider is dragged (the view draws its quicker draft). */
    @Benchmark
    public int knobToRepaint() {
        return repaint(true);
    }

    /** On release, and for a spinner or undo: the full drawing. */
    @Benchmark
    public int knobToFullRepaint() {
        return repaint(false);
    }

    /** The full drawing with the loop closed (issue 7): the closure after steps 3-6, and its mark. */
    @Benchmark
    public int knobToFullRepaintClosed() {
        return repaint(false, true);
    }

    private int repaint(boolean draft) {
        return repaint(draft, false);
    }

    private int repaint(boolean draft, boolean closed) {
        tick++;
        Knobs k = base.with(Knobs.Knob.K, 0.50 + (tick % 100) * 0.001)
                .with(Knobs.Knob.X_OFF, (tick % 7) * 0.1)
                .with(Knobs.Knob.ROTATION, tick % 360)
                .withLoopClosed(closed);
        SessionAnalysis.Walk w = analysis.walk(k);
        var c = w.closure();
        Graphics2D g = screen.createGraphics();
        TrajectoryPainter.paint(
                g,
                screen.getWidth(),
                screen.getHeight(),
                vp,
                Palette.LIGHT,
                w.shown(),
                analysis.prepared().table().stops(),
                backdrop,
                Double.NaN,
                draft,
                c == null
                        ? null
                        : new TrajectoryPainter.LoopMark(
                                c.openEnd().east(), c.openEnd().north(), c.misclosureM()));
        g.dispose();
        return screen.getRGB(600, 400);
    }
}
