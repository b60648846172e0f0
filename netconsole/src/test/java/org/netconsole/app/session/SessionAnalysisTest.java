package org.netconsole.app.session;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.offset;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.netconsole.app.Demo;
import org.netconsole.app.gui.TrajectoryPainter;
import org.netconsole.app.model.LiveModel;
import org.netconsole.app.model.ModelSnapshot;
import org.netconsole.app.model.PacketRecord;
import org.netconsole.core.msg.Message;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.link.replay.Timeline;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.matching.ControlPoint;
import org.netconsole.maps.matching.LoopClosure;
import org.netconsole.maps.matching.MapMatcher;
import org.netconsole.maps.matching.Trajectories;

/** The Trajectory/Plots presenter on the demo field test, without a display. */
public class SessionAnalysisTest {
    public static ModelSnapshot demo;
    public static List<Message> messages;

    @BeforeAll
    public static void feedTheDemo() {
        Timeline t = Demo.timeline(0);
        LiveModel m = new LiveModel();
        byte[] buf = new byte[t.maxChunk()];
        for (int i = 0; i < t.size(); i++) {
            m.onBytes(buf, 0, t.chunk(i, buf), t.timeMicros(i));
        }
        demo = m.snapshot();
        messages = new ArrayList<>();
        for (PacketRecord r : demo.packets()) {
            messages.add(r.message());
        }
    }

    @Test
    void defaultsComeFromTheHeaderAndTheDistanceScalesWithK() {
        SessionKey key = demo.sessions().get(0).key();
        List<Integer> progress = new ArrayList<>();
        SessionAnalysis a =
                SessionAnalysis.prepare(messages, key, DetectorSettings.DEFAULTS, progress::add, () -> false);
        var header = demo.session(key).header();
        assertThat(a.defaults().startEast()).isEqualTo(header.startXDm() / 10.0);
        assertThat(a.defaults().startNorth()).isEqualTo(header.startYDm() / 10.0);
        assertThat(a.prepared().lines().size()).isEqualTo(demo.session(key).received());
        assertThat(progress).endsWith(100).isSorted();
        Trajectory t = a.compute(a.defaults());
        double d = t.distanceM();
        assertThat(t.count()).isPositive();
        assertThat(a.compute(a.defaults().with(Knobs.Knob.K, 0.66)).distanceM() / d)
                .isCloseTo(0.66 / 0.55, org.assertj.core.data.Offset.offset(1e-9));
        // the start knob moves the whole walk
        Trajectory moved =
                a.compute(a.defaults().with(Knobs.Knob.START_E, a.defaults().startEast() + 5));
        assertThat(moved.east()[moved.count() - 1] - a.compute(a.defaults()).east()[moved.count() - 1])
                .isCloseTo(5, org.assertj.core.data.Offset.offset(1e-9));
        // the offsets knobs keep the walk's scale factors
        var cal = a.calibration(a.defaults().with(Knobs.Knob.X_OFF, 1.5));
        assertThat(cal.xsf()).isEqualTo(a.autoCalibration().xsf());
        assertThat(cal.xoff()).isEqualTo(1.5);
        long accepted = a.candidates().stream().filter(a::isAccepted).count();
        assertThat(accepted).isEqualTo(2L * a.prepared().steps().count());
        assertThat(a.candidates().size()).isGreaterThan((int) accepted);
    }

    @Test
    void theClosedWalkEndsAtTheStartIsTheMapsClosureAndStaysClosedAsTheKnobsMove() {
        SessionAnalysis a = SessionAnalysis.prepare(
                messages, demo.sessions().get(0).key(), DetectorSettings.DEFAULTS, p -> {}, () -> false);
        Knobs k = a.defaults().withLoopClosed(true);
        SessionAnalysis.Walk open = a.walk(a.defaults());
        assertThat(open.closure()).isNull();
        assertThat(open.shown()).isSameAs(open.open());
        double endE = open.open().endEast(), endN = open.open().endNorth();
        SessionAnalysis.Walk w = a.walk(k);
        Trajectory closed = w.shown();
        assertThat(closed.count()).isEqualTo(w.open().count());
        assertThat(closed.endEast()).isCloseTo(closed.startEast(), offset(1e-9));
        assertThat(closed.endNorth()).isCloseTo(closed.startNorth(), offset(1e-9));
        assertThat(w.closure().openEnd()).isEqualTo(new LocalPoint(endE, endN));
        assertThat(w.closure().misclosure().east()).isCloseTo(endE - k.startEast(), offset(1e-9));
        assertThat(w.closure().misclosure().north()).isCloseTo(endN - k.startNorth(), offset(1e-9));
        // the maps module's compass rule on the same walk
        var steps = Trajectories.steps(w.open());
        var expected = LoopClosure.wholeWalk(steps).apply(steps, Trajectories.start(w.open()));
        for (int i = 0; i < closed.count(); i += 97) {
            assertThat(closed.east()[i]).isCloseTo(expected.get(i).east(), offset(1e-9));
            assertThat(closed.north()[i]).isCloseTo(expected.get(i).north(), offset(1e-9));
        }
        // a knob move re-applies it: still closed, and the misclosure a similarity about the start scales
        // by K and turns with the rotation
        double mis = w.closure().misclosureM();
        SessionAnalysis.Walk moved = a.walk(k.with(Knobs.Knob.K, 0.6).with(Knobs.Knob.ROTATION, 10));
        assertThat(moved.shown().endEast()).isCloseTo(k.startEast(), offset(1e-9));
        assertThat(moved.shown().endNorth()).isCloseTo(k.startNorth(), offset(1e-9));
        assertThat(moved.closure().misclosureM()).isCloseTo(mis * 0.6 / 0.55, offset(1e-6));
    }

    @Test
    void withTheLoopClosedFitMatchesTheClosedWalkAsTheCliDoesAndItsResidualsAreTheWalkShownAfterIt() {
        SessionAnalysis a = SessionAnalysis.prepare(
                messages, demo.sessions().get(0).key(), DetectorSettings.DEFAULTS, p -> {}, () -> false);
        // the truth at three times: the closed walk with the computed knobs; the operator's knobs are off
        Knobs good = a.defaults().withLoopClosed(true);
        Trajectory t = a.walk(good).shown();
        List<ControlPoint> pts = new ArrayList<>();
        for (int i : new int[] {t.count() / 5, t.count() / 2, 4 * t.count() / 5}) {
            pts.add(ControlPoint.at(t.timeS()[i], t.east()[i] + 0.3 * (i % 3), t.north()[i] - 0.2));
        }
        Knobs off = good.with(Knobs.Knob.K, 0.6)
                .with(Knobs.Knob.ROTATION, 7)
                .with(Knobs.Knob.START_E, good.startEast() + 4);
        MapMatcher.Result r = a.fit(off, pts);
        assertThat(r.closure()).isNotNull();
        // the CLI's call (process --close-loop --control-point): closure of the whole walk, then the fit
        Trajectory openOff = a.compute(off);
        MapMatcher.Result cli = MapMatcher.fit(openOff, pts, LoopClosure.wholeWalk(Trajectories.steps(openOff)));
        assertThat(r.correction()).isEqualTo(cli.correction());
        Knobs fitted = SessionAnalysis.fitted(off, r);
        assertThat(fitted.loopClosed()).isTrue();
        assertThat(fitted.xOff()).isEqualTo(off.xOff());
        // within 1.5 %: the control points lie up to 0.6 m off the walk
        assertThat(fitted.k()).isCloseTo(good.k(), offset(0.008));
        assertThat(fitted.rotationDeg()).isCloseTo(0, offset(0.5));
        // the residuals the fit reports are those of the closed walk drawn with the fitted knobs
        Trajectory after = a.walk(fitted).shown();
        for (MapMatcher.Residual res : r.residuals()) {
            var drawn = TrajectoryPainter.positionAt(after, res.point().timeS());
            assertThat(drawn.distance(
                            res.point().position().east(),
                            res.point().position().north()))
                    .isCloseTo(res.errorM(), offset(1e-6));
        }
        // with the loop open the same points give another fit: the closure is part of it
        assertThat(a.fit(off.withLoopClosed(false), pts).correction()).isNotEqualTo(r.correction());
        assertThatThrownBy(() -> a.fit(off, List.of())).hasMessageContaining("no control points");
    }

    @Test
    void cancellingReturnsNothingAndAnUnknownSessionIsOneClearError() {
        SessionKey key = demo.sessions().get(0).key();
        assertThat(SessionAnalysis.prepare(messages, key, DetectorSettings.DEFAULTS, p -> {}, () -> true))
                .isNull();
        assertThatThrownBy(() -> SessionAnalysis.prepare(
                        messages, new SessionKey(0x8002, 9), DetectorSettings.DEFAULTS, p -> {}, () -> false))
                .hasMessageContaining("no lines of session 8002-9");
    }
}
