package org.netconsole.bench;

import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.Arrays;
import org.netconsole.app.gui.TrajectoryPainter;
import org.netconsole.app.session.Knobs;
import org.netconsole.app.session.SessionAnalysis;
import org.netconsole.app.session.SessionDocument;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.toolkit.Palette;
import org.netconsole.toolkit.Viewport;

/**
 * Benchmark command for the knob-to-repaint latency (issue 4: <= 16 ms for a 2-hour session):
 * the knob edit through the session document (one command, folded into the drag's), then the same
 * work as {@link KnobRepaintBenchmark#knobToFullRepaint} (steps 3-6 into the reused
 * buffer, then the Trajectory view's painter into a 1200 x 800 image), repeated, reporting the
 * median and 95th percentile of both wall time and the thread's CPU time; then the same with the
 * loop closed (issue 7: the closure re-applied after steps 3-6, the misclosure mark drawn). On a machine shared
 * with other builds the wall time includes waiting for a core; the CPU time is the work itself,
 * what one free core would take. Usage: {@code java -cp bench/target/benchmarks.jar
 * org.netconsole.bench.KnobLatency [steps] [moves]}.
 */
public final class KnobLatency {
    private KnobLatency() {}

    public static void main(String[] args) {
        int steps = args.length > 0 ? Integer.parseInt(args[0]) : 25_000;
        int moves = args.length > 1 ? Integer.parseInt(args[1]) : 400;
        System.setProperty("java.awt.headless", "true");
        SessionAnalysis a = SessionAnalysis.prepare(
                SyntheticSession.exfil(steps, 0.02, 0.05, 3),
                new SessionKey(0x8001, 1),
                DetectorSettings.DEFAULTS,
                p -> {},
                () -> false);
        BufferedImage screen = new BufferedImage(1200, 800, BufferedImage.TYPE_INT_RGB);
        Knobs base = a.defaults();
        Trajectory first = a.compute(base);
        Viewport vp = Viewport.fit(TrajectoryPainter.bounds(first), 1200, 800, 40);
        ThreadMXBean mx = ManagementFactory.getThreadMXBean();
        SessionDocument doc = new SessionDocument();
        doc.open(base, base);
        for (int run = 0; run < 4; run++) {
            boolean draft = run % 2 == 0;
            boolean closed = run >= 2;
            double[] wall = new double[moves];
            double[] cpu = new double[moves];
            for (int i = -moves / 2; i < moves; i++) { // the first half-run warms the JIT up
                long c0 = mx.getCurrentThreadCpuTime();
                long w0 = System.nanoTime();
                Knobs k = base.with(Knobs.Knob.K, 0.50 + (i & 63) * 0.001).with(Knobs.Knob.ROTATION, (i & 7) * 0.5);
                doc.editKnobs("drag", k.withLoopClosed(closed), true); // as a slider drag reaches the document
                SessionAnalysis.Walk w = a.walk(doc.knobs());
                var c = w.closure();
                Graphics2D g = screen.createGraphics();
                TrajectoryPainter.paint(
                        g,
                        1200,
                        800,
                        vp,
                        Palette.LIGHT,
                        w.shown(),
                        a.prepared().table().stops(),
                        null,
                        Double.NaN,
                        draft,
                        c == null
                                ? null
                                : new TrajectoryPainter.LoopMark(
                                        c.openEnd().east(), c.openEnd().north(), c.misclosureM()));
                g.dispose();
                if (i >= 0) {
                    wall[i] = (System.nanoTime() - w0) / 1e6;
                    cpu[i] = (mx.getCurrentThreadCpuTime() - c0) / 1e6;
                }
            }
            Arrays.sort(wall);
            Arrays.sort(cpu);
            System.out.printf(
                    "%s repaint%s, %d steps (%.0f m): wall median %.1f ms, p95 %.1f ms; "
                            + "CPU median %.1f ms, p95 %.1f ms (%d knob moves)%n",
                    draft ? "draft (while dragging)" : "full (on release)",
                    closed ? " with the loop closed" : "",
                    first.count(),
                    first.distanceM(),
                    wall[moves / 2],
                    wall[moves * 95 / 100],
                    cpu[moves / 2],
                    cpu[moves * 95 / 100],
                    moves);
        }
    }
}
