package org.netconsole.core.dr;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Executor;
import org.junit.jupiter.api.Test;
import org.netconsole.core.heading.CompassCalibration;
import org.netconsole.core.msg.Line;
import org.netconsole.core.reassembly.SessionLines;
import org.netconsole.core.testing.SyntheticWalk;
import org.netconsole.core.testing.SyntheticWalk.Gait;
import org.netconsole.core.testing.SyntheticWalk.Segment;
import org.netconsole.core.trajectory.Trajectory;

/** {@link DeadReckoning#prepareAndReconstruct}: the calibration on another thread, the result of the plain calls. */
class PrepareAndReconstructTest {
    /** A circle between the calibration marks, then a walk that turns: the auto calibration fits and refines. */
    private static SessionLines circleThenWalk() {
        List<Segment> segs = List.of(
                new Segment(2, 0, false),
                new Segment(36, 20, true),
                new Segment(2, 0, false),
                new Segment(40, 8, true),
                new Segment(2, 0, false));
        List<int[]> marks =
                List.of(new int[] {60, Line.Event.CALIBRATION_START}, new int[] {38 * 30, Line.Event.CALIBRATION_END});
        Gait g = Gait.normal().withHardIron(5, -3, 1, 1.0, 1.0);
        List<SessionLines> s = DeadReckoning.reassemble(
                SyntheticWalk.generate(segs, 0, g, false, 9, 0, 0, marks).exfil(0x8001, 1));
        assertThat(s).hasSize(1);
        return s.get(0);
    }

    /** Counts the tasks it runs, each on a thread of its own. */
    private static final class Counting implements Executor {
        final List<Thread> threads = new ArrayList<>();

        @Override
        public synchronized void execute(Runnable r) {
            Thread t = new Thread(r, "test-beside");
            threads.add(t);
            t.start();
        }
    }

    @Test
    void theCalibrationRunsBesideAndTheResultIsThePlainOne() throws InterruptedException {
        SessionLines sl = circleThenWalk();
        DrParameters p = DrParameters.defaults();
        SessionResult plain = DeadReckoning.reconstruct(DeadReckoning.prepare(sl, p.detector(), p.k()), p);
        Counting beside = new Counting();
        SessionResult r = DeadReckoning.prepareAndReconstruct(sl, p, beside);
        assertThat(beside.threads).hasSize(1);
        beside.threads.get(0).join();
        assertThat(plain.calibrationNote()).startsWith("auto: from the calibration walk");
        assertThat(r.calibrationNote()).isEqualTo(plain.calibrationNote());
        assertThat(r.calibration()).isEqualTo(plain.calibration());
        assertThat(r.params()).isEqualTo(plain.params());
        assertThat(r.disturbances()).isEqualTo(plain.disturbances());
        assertThat(r.session().table()).isNotNull();
        Trajectory a = plain.trajectory();
        Trajectory b = r.trajectory();
        assertThat(b.count()).isEqualTo(a.count()).isPositive();
        assertThat(b.east()).containsExactly(a.east());
        assertThat(b.north()).containsExactly(a.north());
        assertThat(b.headingDeg()).containsExactly(a.headingDeg());
        assertThat(b.lengthM()).containsExactly(a.lengthM());
    }

    @Test
    void knobsWithoutTheAutoCalibrationRunOnThisThreadAlone() {
        SessionLines sl = circleThenWalk();
        DrParameters p = DrParameters.defaults().withCalibration(CalibrationChoice.NONE);
        Counting beside = new Counting();
        SessionResult r = DeadReckoning.prepareAndReconstruct(sl, p, beside);
        assertThat(beside.threads).isEmpty();
        assertThat(r.calibration()).isEqualTo(CompassCalibration.NONE);
    }

    @Test
    void whatTheCalibrationThrowsIsThrownAsItself() {
        SessionLines sl = circleThenWalk();
        Executor failing = r -> {
            throw new IllegalStateException("no thread");
        };
        assertThatThrownBy(() -> DeadReckoning.prepareAndReconstruct(sl, DrParameters.defaults(), failing))
                .isInstanceOf(IllegalStateException.class)
                .hasMessage("no thread");
    }
}
