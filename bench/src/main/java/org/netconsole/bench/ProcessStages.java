package org.netconsole.bench;

import java.io.IOException;
import java.io.OutputStream;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.nio.file.Path;
import java.time.Instant;
import java.util.List;
import org.netconsole.app.cli.DrInputs;
import org.netconsole.core.dr.DeadReckoning;
import org.netconsole.core.dr.DrParameters;
import org.netconsole.core.dr.PreparedSession;
import org.netconsole.core.dr.SessionResult;
import org.netconsole.maps.export.ExportFormat;
import org.netconsole.maps.export.ExportTrack;

/**
 * {@code process}'s stages on one capture, each timed by this thread's CPU time (on a shared machine the CPU time is
 * what the code costs; wall time also counts the waits for a core): read and reassemble, prepare (steps 1-2 and the
 * tilt compensation), reconstruct (calibration and steps 3-6), the CSV and the GeoJSON (written to nowhere). The first
 * run is the cold one a {@code process} command pays; later runs show the code warmed. Public API only, so it also
 * runs against an older jar: {@code java -cp bench/target/classes:OLD.jar org.netconsole.bench.ProcessStages ...}.
 *
 * <pre>java -cp bench/target/benchmarks.jar org.netconsole.bench.ProcessStages CAPTURE [RUNS]</pre>
 */
public final class ProcessStages {
    private ProcessStages() {}

    public static void main(String[] args) throws IOException {
        if (args.length < 1) {
            System.err.println("usage: ProcessStages CAPTURE [RUNS]");
            System.exit(2);
        }
        Path capture = Path.of(args[0]);
        int runs = args.length > 1 ? Integer.parseInt(args[1]) : 5;
        ThreadMXBean mx = ManagementFactory.getThreadMXBean();
        System.out.println("run  read  prepare  reconstruct  csv  geojson  (ms of thread CPU)");
        for (int run = 1; run <= runs; run++) {
            long t0 = mx.getCurrentThreadCpuTime();
            DrInputs.Loaded loaded = DrInputs.load(List.of(capture), null);
            long t1 = mx.getCurrentThreadCpuTime();
            DrParameters p = DrParameters.defaults();
            PreparedSession prepared = DeadReckoning.prepare(loaded.sessions().get(0), p.detector());
            long t2 = mx.getCurrentThreadCpuTime();
            SessionResult r = DeadReckoning.reconstruct(prepared, p);
            long t3 = mx.getCurrentThreadCpuTime();
            ExportTrack track = ExportTrack.of("bench", Instant.EPOCH, r.trajectory(), null);
            ExportFormat.CSV.write(track, OutputStream.nullOutputStream());
            long t4 = mx.getCurrentThreadCpuTime();
            ExportFormat.GEOJSON.write(track, OutputStream.nullOutputStream());
            long t5 = mx.getCurrentThreadCpuTime();
            System.out.printf(
                    "%3d %5d %8d %12d %4d %8d   (%d steps)%n",
                    run,
                    ms(t1 - t0),
                    ms(t2 - t1),
                    ms(t3 - t2),
                    ms(t4 - t3),
                    ms(t5 - t4),
                    r.trajectory().count());
        }
    }

    private static long ms(long nanos) {
        return nanos / 1_000_000;
    }
}
