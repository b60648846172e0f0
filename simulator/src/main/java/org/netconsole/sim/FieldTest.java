package org.netconsole.sim;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.stats.Medians;
import org.netconsole.core.wire.Dialect;
import org.netconsole.sim.firmware.NavLine;
import org.netconsole.sim.firmware.NavMoteFirmware;
import org.netconsole.sim.listener.ListenerView;
import org.netconsole.sim.network.Backbone;
import org.netconsole.sim.network.DumpResult;
import org.netconsole.sim.network.DumpSimulator;
import org.netconsole.sim.network.EepromFaults;
import org.netconsole.sim.network.ExfilSimulator;
import org.netconsole.sim.network.RelayArrival;
import org.netconsole.sim.network.UartWriter;
import org.netconsole.sim.output.CaptureTimeline;
import org.netconsole.sim.output.GroundTruth;
import org.netconsole.sim.sensor.BodyIron;
import org.netconsole.sim.sensor.Mounting;
import org.netconsole.sim.sensor.RawSamples;
import org.netconsole.sim.sensor.SensorConfig;
import org.netconsole.sim.sensor.SensorModel;
import org.netconsole.sim.sensor.WeinbergCalibration;
import org.netconsole.sim.site.LocalField;
import org.netconsole.sim.site.MagneticDipole;
import org.netconsole.sim.site.NetMoteGrid;
import org.netconsole.sim.site.Vec2;
import org.netconsole.sim.walker.GaitShape;
import org.netconsole.sim.walker.Placement;
import org.netconsole.sim.walker.Subject;
import org.netconsole.sim.walker.Walk;

/**
 * A whole simulated field test, deterministic for a seed: walker, sensor physics, NavMote firmware,
 * dump, EEPROM faults, exfil and telemetry, the RelayMote and Listener UARTs, and the ground truth.
 * Each concern draws from its own random stream, so e.g. a raw-mode run sees the same sensor samples
 * as an extremum run with the same seed.
 */
public final class FieldTest {
    /** The AM group of the deployment (TinyOS 1.x default). */
    public static final int GROUP = Dialect.DEFAULT_GROUP;
    /** Truth path sampling: every 3rd tick (0.1 s at 30 Hz). */
    public static final int PATH_EVERY_TICKS = 3;

    private FieldTest() {}

    public static SimulationResult run(ScenarioSpec spec, long seed, LossProfile profile, Dialect dialect) {
        return run(spec, seed, profile, dialect, MagneticDisturbances.SITE);
    }

    /** A run in the given magnetic environment (the site's steel, strong sources along the walk, or none). */
    public static SimulationResult run(
            ScenarioSpec spec, long seed, LossProfile profile, Dialect dialect, MagneticDisturbances magnetics) {
        spec = spec.withCircle(Scenarios.drawCircle(spec, Rng.stream(seed, "calibration-circle")));
        Scenarios.Layout layout = Scenarios.layout(spec);
        Subject subject = spec.subject();
        GaitShape shape = GaitShape.typical(subject.placement(), Rng.stream(seed, "shape"));
        Walk walk = Walk.generate(layout.plan(), subject, shape, Rng.stream(seed, "gait"));

        // Weinberg: K * (Amax - Amin)^(1/4) = true length * (1 + e) * (1 + pace bias) per step.
        double rate = 30.0;
        Rng wr = Rng.stream(seed, "weinberg");
        double[] target = new double[walk.steps().size()];
        for (int i = 0; i < target.length; i++) {
            // Weinberg reads the swing of the step walked after the heel strike, not the initiation before it
            double l = walk.steps().get(i).length() - walk.initiationM(i);
            double e = subject.weinbergScatter() * wr.gaussian();
            double bias = subject.weinbergBias(walk.steps().get(i).pace());
            target[i] = spec.surfaceGain() * StrictMath.pow(l * (1 + e) * (1 + bias) / subject.k(), 4);
        }
        boutEndSwings(walk, target);
        double[] achieved = WeinbergCalibration.calibrate(walk, rate, target);

        Rng body = Rng.stream(seed, "body");
        BodyIron iron = spec.iron() != null ? spec.iron() : BodyIron.typical(body);
        Mounting mounting = spec.mounting() != null ? spec.mounting() : typicalMounting(subject.placement(), body);
        List<MagneticDipole> dipoles = new ArrayList<>(magnetics.dipoles());
        if (magnetics.alongWalk()) {
            var path = layout.plan().path();
            dipoles.addAll(MagneticDisturbances.alongPath(
                    path, layout.calibrationLengthM(), path.length(), spec.field(), Rng.stream(seed, "magnetic")));
        }
        List<LocalField> local =
                new ArrayList<>(magnetics.siteSteel() ? layout.site().anomalies() : List.of());
        local.addAll(dipoles);
        SensorConfig sensor = SensorConfig.of(spec.field(), iron, mounting, local);
        RawSamples samples = SensorModel.simulate(walk, sensor, Rng.stream(seed, "sensor-noise"));

        long globalAtZero = 3_600_000L + Rng.stream(seed, "clock").nextInt(600_000);
        Vec2 start = layout.start();
        NavMoteFirmware.Session session = new NavMoteFirmware.Session(
                spec.navmote(),
                3000,
                (int) Math.round(start.east() * 10),
                (int) Math.round(start.north() * 10),
                globalAtZero,
                spec.rawMode());
        List<NavMoteFirmware.EventMark> marks = new ArrayList<>();
        int calStartTick = -1;
        int calEndTick = -1;
        if (walk.calibrationStartT() >= 0) {
            calStartTick = (int) Math.ceil(walk.calibrationStartT() * rate);
            calEndTick = (int) Math.ceil(walk.calibrationEndT() * rate);
            marks.add(new NavMoteFirmware.EventMark(calStartTick, Line.Event.CALIBRATION_START));
            marks.add(new NavMoteFirmware.EventMark(calEndTick, Line.Event.CALIBRATION_END));
        }
        List<NavLine> lines = NavMoteFirmware.run(samples, session, marks);
        double sessionEnd = (samples.size() - 1) / rate;

        var deployment = layout.site().deployment();
        DumpResult dump = DumpSimulator.run(
                lines,
                spec.navmote(),
                spec.session(),
                t -> walk.positionAt(Math.min(t, walk.duration())),
                sessionEnd,
                deployment,
                profile,
                Rng.stream(seed, "dump"));
        EepromFaults.Outcome eeprom =
                EepromFaults.apply(dump.stores(), dump.storedBy(), profile, Rng.stream(seed, "eeprom"));
        Backbone backbone = new Backbone(deployment);
        List<RelayArrival> arrivals = new ArrayList<>(ExfilSimulator.run(
                eeprom.stores(),
                dump,
                backbone,
                spec.navmote(),
                spec.session(),
                globalAtZero,
                profile,
                Rng.stream(seed, "exfil")));
        addForeignTraffic(arrivals, deployment.netmotes(), profile, Rng.stream(seed, "foreign"));

        List<UartWriter.Outgoing> out = new ArrayList<>(arrivals.size());
        for (RelayArrival a : arrivals) {
            int dest = a.message() instanceof Message.Raw ? 0xFFFF : Backbone.RELAY;
            out.add(UartWriter.Outgoing.of(a.t(), a.lastHop(), dest, a.message()));
        }
        UartWriter.Result relay = UartWriter.write(
                out,
                dialect,
                GROUP,
                profile.uartCorruptFrames(),
                profile.uartNoisePerMinute(),
                profile.truncatedEnds(),
                Rng.stream(seed, "relay-uart"));
        ListenerView.Capture listener =
                ListenerView.capture(dump.air(), dialect, GROUP, profile, Rng.stream(seed, "listener"));

        GroundTruth truth = truth(
                spec,
                seed,
                profile,
                dialect,
                layout,
                walk,
                achieved,
                iron,
                mounting,
                calStartTick,
                calEndTick,
                lines,
                dump,
                eeprom,
                backbone,
                arrivals,
                relay,
                listener,
                globalAtZero,
                rate,
                sensor,
                dipoles);
        double[] times = new double[arrivals.size()];
        for (int i = 0; i < times.length; i++) {
            times[i] = arrivals.get(i).t();
        }
        CaptureTimeline relayTimeline = new CaptureTimeline(times, relay.offsets(), relay.bytes().length);
        return new SimulationResult(relay.bytes(), listener.bytes(), truth, relayTimeline, listener.timeline());
    }

    /**
     * Other traffic the RelayMote forwards: routing beacons of the backbone (MintRoute's AM 0xFA
     * multihop and AM 0x11 route updates in TinyOS 1.x), broadcast, with payloads of 10..20 bytes.
     */
    static void addForeignTraffic(List<RelayArrival> arrivals, List<Integer> netmotes, LossProfile profile, Rng rng) {
        if (arrivals.isEmpty() || profile.foreignPerMinute() <= 0) {
            return;
        }
        double t0 = arrivals.get(0).t();
        double t1 = arrivals.get(arrivals.size() - 1).t();
        int n = (int) Math.round(profile.foreignPerMinute() * (t1 - t0) / 60);
        for (int i = 0; i < n; i++) {
            byte[] payload = new byte[10 + rng.nextInt(11)];
            for (int j = 0; j < payload.length; j++) {
                payload[j] = (byte) rng.nextInt(256);
            }
            int am = rng.chance(0.5) ? 0xFA : 0x11;
            arrivals.add(new RelayArrival(
                    rng.uniform(t0, t1), netmotes.get(rng.nextInt(netmotes.size())), new Message.Raw(am, payload), -1));
        }
        arrivals.sort(java.util.Comparator.comparingDouble(RelayArrival::t));
    }

    /**
     * A bout's first and closing steps swing {@link Walk#FIRST_SWING} and {@link Walk#CLOSING_SWING} of its median
     * regular step, not Weinberg's (the first heel strike arrests the fall of gait initiation; the closing pair is
     * the last impact and the rise over both feet).
     */
    static void boutEndSwings(Walk walk, double[] target) {
        List<Walk.Step> st = walk.steps();
        int first = 0;
        for (int i = 0; i < st.size(); i++) {
            if (!st.get(i).closing()) {
                continue;
            }
            if (i > first) {
                double[] own = Arrays.copyOfRange(target, first, i);
                double median = Medians.ofFirst(own, own.length);
                target[i] = Walk.CLOSING_SWING * median;
                // a bout of one or two regular steps has no walking median to lift its first step to
                if (i - first >= 3) {
                    target[first] = Walk.FIRST_SWING * median;
                }
            }
            first = i + 1;
        }
    }

    /**
     * Mounting offsets: a belt-worn box is never exactly aligned. Waist: yaw within a few degrees of
     * the walking direction, a few degrees of pitch and roll. Lower back: the belt on the sacrum sits
     * on a surface inclined forward, about 8 deg of nose-down pitch.
     */
    static Mounting typicalMounting(Placement placement, Rng rng) {
        double pitch = placement == Placement.LOWER_BACK ? -8 : 2;
        return new Mounting(rng.gaussian(0, 3), pitch + rng.gaussian(0, 2), rng.gaussian(0, 2));
    }

    private static GroundTruth truth(
            ScenarioSpec spec,
            long seed,
            LossProfile profile,
            Dialect dialect,
            Scenarios.Layout layout,
            Walk walk,
            double[] achieved,
            BodyIron iron,
            Mounting mounting,
            int calStartTick,
            int calEndTick,
            List<NavLine> lines,
            DumpResult dump,
            EepromFaults.Outcome eeprom,
            Backbone backbone,
            List<RelayArrival> arrivals,
            UartWriter.Result relay,
            ListenerView.Capture listener,
            long globalAtZero,
            double rate,
            SensorConfig sensor,
            List<MagneticDipole> dipoles) {
        Subject s = spec.subject();
        var plan = layout.plan();
        var path = plan.path();
        List<GroundTruth.StepTruth> steps = new ArrayList<>();
        double total = 0;
        double walkDist = 0;
        for (Walk.Step st : walk.steps()) {
            Vec2 a = path.pointAt(st.sStart());
            Vec2 b = path.pointAt(st.sEnd());
            steps.add(new GroundTruth.StepTruth(
                    st.index(),
                    r4(st.tStart()),
                    r4(st.tEnd()),
                    (int) Math.round(st.tStart() * rate),
                    (int) Math.round(st.tEnd() * rate),
                    r4(a.east()),
                    r4(a.north()),
                    r4(b.east()),
                    r4(b.north()),
                    r4(b.minus(a).headingDeg()),
                    r4(st.length()),
                    r4(st.pace()),
                    st.calibration(),
                    r4(achieved[st.index()]),
                    st.closing(),
                    GroundTruth.LocalFieldTruth.at(sensor, path.pointAt((st.sStart() + st.sEnd()) / 2))));
            total += st.length();
            if (!st.calibration()) {
                walkDist += st.length();
            }
        }
        List<GroundTruth.StopTruth> stops = new ArrayList<>();
        for (Walk.Stand st : walk.stands()) {
            Vec2 p = path.pointAt(st.s());
            stops.add(new GroundTruth.StopTruth(
                    r4(st.tStart()), r4(st.tEnd()), r4(p.east()), r4(p.north()), st.reason()));
        }
        List<GroundTruth.PathPoint> pathPts = new ArrayList<>();
        int nTicks = (int) Math.floor(walk.duration() * rate) + 1;
        for (int k = 0; k < nTicks; k += PATH_EVERY_TICKS) {
            double t = k / rate;
            Vec2 p = walk.positionAt(t);
            pathPts.add(new GroundTruth.PathPoint(r4(t), r4(p.east()), r4(p.north())));
        }

        // Fate of every line.
        int n = lines.size();
        int[] copies = new int[n];
        boolean[] corrupted = new boolean[n];
        int exfilPackets = 0;
        int telemetryPackets = 0;
        int foreignPackets = 0;
        byte[][] original = new byte[n][];
        for (int i = 0; i < n; i++) {
            original[i] = lines.get(i).line().encode();
        }
        for (int i = 0; i < arrivals.size(); i++) {
            if (!relay.delivered()[i]) {
                continue;
            }
            RelayArrival a = arrivals.get(i);
            if (a.message() instanceof Message.Exfil x) {
                exfilPackets++;
                copies[a.lineIndex()]++;
                if (!Arrays.equals(x.line().encode(), original[a.lineIndex()])) {
                    corrupted[a.lineIndex()] = true;
                }
            } else if (a.message() instanceof Message.Telemetry) {
                telemetryPackets++;
            } else {
                foreignPackets++;
            }
        }
        List<GroundTruth.LineTruth> lt = new ArrayList<>(n);
        int reached = 0;
        int dupCopies = 0;
        int corruptCount = 0;
        for (int i = 0; i < n; i++) {
            NavLine l = lines.get(i);
            if (copies[i] > 0) {
                reached++;
                dupCopies += copies[i] - 1;
            }
            if (corrupted[i]) {
                corruptCount++;
            }
            lt.add(new GroundTruth.LineTruth(
                    i,
                    l.lineSeq(),
                    String.valueOf(l.line().kind()),
                    l.line().tick(),
                    r4(l.createdS()),
                    List.copyOf(dump.storedBy().get(i)),
                    dump.ackedBy()[i],
                    eeprom.lostIndices().contains(i),
                    copies[i],
                    copies[i] > 0,
                    corrupted[i]));
        }
        var dep = layout.site().deployment();
        List<GroundTruth.NodeTruth> nodes = new ArrayList<>();
        for (int id : dep.netmotes()) {
            Vec2 p = dep.position(id);
            nodes.add(new GroundTruth.NodeTruth(
                    id,
                    NetMoteGrid.col(id),
                    NetMoteGrid.row(id),
                    r4(p.east()),
                    r4(p.north()),
                    backbone.connected(id) ? backbone.parent(id) : -1,
                    backbone.hops(id)));
        }
        GroundTruth.NetworkTruth network = new GroundTruth.NetworkTruth(
                dep.grid().spacingM(),
                dep.relay().east(),
                dep.relay().north(),
                dep.backboneRangeM(),
                dep.dumpRangeM(),
                nodes);
        int delivered = 0;
        for (boolean d : relay.delivered()) {
            if (d) {
                delivered++;
            }
        }
        GroundTruth.Summary summary = new GroundTruth.Summary(
                n,
                reached,
                n - reached,
                r6((n - reached) / (double) n),
                dupCopies,
                corruptCount,
                eeprom.lostIndices().size(),
                delivered,
                relay.corruptedFrames(),
                relay.noiseBytes(),
                exfilPackets,
                telemetryPackets,
                foreignPackets,
                listener.heard(),
                PATH_EVERY_TICKS / rate);
        var field = spec.field();
        GroundTruth.Magnetic magnetic = new GroundTruth.Magnetic(
                field.declinationDeg(),
                field.inclinationDeg(),
                field.totalUt(),
                r6(field.horizontalUt()),
                round(iron.hardIronUt().toArray()),
                roundAll(iron.softIron().toArray()),
                dipoles);
        GroundTruth.MountingInfo mi = new GroundTruth.MountingInfo(
                r4(mounting.yawDeg()),
                r4(mounting.pitchDeg()),
                r4(mounting.rollDeg()),
                r4(mounting.headingCorrectionDeg()));
        double calLen = layout.calibrationLengthM();
        // Times from the ticks that bracket the circle (the 'E' lines), not from its length.
        GroundTruth.Calibration cal = new GroundTruth.Calibration(
                calStartTick >= 0,
                calStartTick,
                calEndTick,
                calStartTick >= 0 ? r4(calStartTick / rate) : 0,
                calEndTick >= 0 ? r4(calEndTick / rate) : 0,
                layout.calibrationRadiusM(),
                r4(calLen),
                calLen > 0 ? r4(spec.circle().speedMs()) : 0);
        GroundTruth.SubjectInfo si = new GroundTruth.SubjectInfo(
                s.name(),
                s.k(),
                r4(s.cadenceHz()),
                r4(s.stepLengthM()),
                s.legLengthM(),
                s.placement().id(),
                spec.pace(),
                spec.surfaceGain(),
                s.weinbergScatter(),
                s.stepLengthCv(),
                s.stepTimeCv());
        return new GroundTruth(
                GroundTruth.FORMAT_VERSION,
                spec.scenario().id(),
                seed,
                profile.name(),
                dialect.id(),
                layout.site().name(),
                si,
                rate,
                spec.navmote(),
                spec.session(),
                globalAtZero,
                layout.start().east(),
                layout.start().north(),
                layout.startHeadingDeg(),
                magnetic,
                mi,
                cal,
                r4(total),
                r4(walkDist),
                r4(walk.duration()),
                steps.size(),
                steps,
                stops,
                pathPts,
                lt,
                network,
                summary);
    }

    static double r4(double v) {
        return Math.round(v * 1e4) / 1e4;
    }

    static double r6(double v) {
        return Math.round(v * 1e6) / 1e6;
    }

    private static double[] round(double[] v) {
        double[] r = new double[v.length];
        for (int i = 0; i < v.length; i++) {
            r[i] = r6(v[i]);
        }
        return r;
    }

    private static double[][] roundAll(double[][] m) {
        double[][] r = new double[m.length][];
        for (int i = 0; i < m.length; i++) {
            r[i] = round(m[i]);
        }
        return r;
    }
}
