package org.netconsole.sim.output;

import java.util.List;
import org.netconsole.sim.sensor.SensorConfig;
import org.netconsole.sim.sensor.Vec3;
import org.netconsole.sim.site.MagneticDipole;
import org.netconsole.sim.site.Vec2;

/**
 * Everything the simulator knows about a simulated field test; written as truth.json
 * (docs/SIMULATOR.md). Positions are metres east/north of the deployment origin; headings degrees
 * clockwise from true north (east = L sin h, north = L cos h); times seconds since the session
 * started (tick 0); ticks at the session's sample rate.
 */
public record GroundTruth(
        int formatVersion,
        String scenario,
        long seed,
        String profile,
        String dialect,
        String site,
        SubjectInfo subject,
        double sampleRateHz,
        int navmote,
        int session,
        long sessionStartGlobalMs,
        double startEast,
        double startNorth,
        double startHeadingDeg,
        Magnetic magnetic,
        MountingInfo mounting,
        Calibration calibration,
        double totalDistanceM,
        double walkDistanceM,
        double durationS,
        int stepCount,
        List<StepTruth> steps,
        List<StopTruth> stops,
        List<PathPoint> path,
        List<LineTruth> lines,
        NetworkTruth network,
        Summary summary) {

    public static final int FORMAT_VERSION = 1;

    /** The subject and the gait parameters actually used. */
    public record SubjectInfo(
            String name,
            double k,
            double cadenceHz,
            double stepLengthM,
            double legLengthM,
            String placement,
            double pace,
            double surfaceGain,
            double weinbergScatter,
            double stepLengthCv,
            double stepTimeCv) {}

    /**
     * Earth field and body iron: measured = softIron * field + hardIron (sensor frame, uT); {@code dipoles}:
     * the strong local sources of the run ({@code MagneticDisturbances}; the site's mild steel is the site's).
     */
    public record Magnetic(
            double declinationDeg,
            double inclinationDeg,
            double totalFieldUt,
            double horizontalFieldUt,
            double[] hardIronUt,
            double[][] softIron,
            List<MagneticDipole> dipoles) {
        public Magnetic {
            dipoles = dipoles == null ? List.of() : List.copyOf(dipoles);
        }
    }

    /**
     * The true field where a step is half done (the Earth's and every local source's), against the Earth's
     * alone: {@code fieldUt} its magnitude, {@code dipDeg} its dip, {@code disturbanceUt} the local sources'
     * magnitude, {@code headingDeg} how far they turn the horizontal field (a compass's error there,
     * positive clockwise).
     */
    public record LocalFieldTruth(double fieldUt, double dipDeg, double disturbanceUt, double headingDeg) {
        public static LocalFieldTruth at(SensorConfig s, Vec2 p) {
            Vec3 e = s.field().ned();
            Vec3 b = s.fieldAt(p);
            double h = Math.hypot(b.x(), b.y());
            double turn = Math.toDegrees(Math.atan2(b.y(), b.x()) - Math.atan2(e.y(), e.x()));
            turn = ((turn + 180) % 360 + 360) % 360 - 180;
            Vec3 d = b.minus(e);
            return new LocalFieldTruth(r4(b.norm()), r4(Math.toDegrees(Math.atan2(b.z(), h))), r4(d.norm()), r4(turn));
        }

        private static double r4(double v) {
            return Math.round(v * 1e4) / 1e4;
        }
    }

    /**
     * Mounting: the sensor frame is the body frame turned by yaw, pitch, roll (ZYX);
     * {@code headingCorrectionDeg} is what to add to the sensor azimuth (after declination) to get the
     * direction of travel.
     */
    public record MountingInfo(double yawDeg, double pitchDeg, double rollDeg, double headingCorrectionDeg) {}

    /** The calibration walk (a circle of {@code radiusM} walked at {@code speedMs}), bracketed by 'E' lines 1 and 2 at these ticks. */
    public record Calibration(
            boolean present,
            int startTick,
            int endTick,
            double startS,
            double endS,
            double radiusM,
            double distanceM,
            double speedMs) {}

    /**
     * One true step, heel strike to next heel strike. {@code east, north} are where it ends (the
     * position after adding this step), {@code startEast, startNorth} where it starts; heading is the
     * direction from start to end; length is the distance walked along the path;
     * {@code amplitudeMs2} the noise-free moving-average Amax - Amin the physics produced for it;
     * {@code closing}: a bout's closing step (the trailing foot brought alongside, half a step); {@code field}: the
     * true field there.
     */
    public record StepTruth(
            int index,
            double tStartS,
            double tEndS,
            int tick,
            int endTick,
            double startEast,
            double startNorth,
            double east,
            double north,
            double headingDeg,
            double lengthM,
            double pace,
            boolean calibration,
            double amplitudeMs2,
            boolean closing,
            LocalFieldTruth field) {}

    /** A stand-still period. */
    public record StopTruth(double tStartS, double tEndS, double east, double north, String reason) {}

    /** The true position (path centre line) at time t, every {@code pathIntervalS}. */
    public record PathPoint(double t, double east, double north) {}

    /**
     * One NavMote line and its fate. {@code storedBy}: NetMotes that wrote it to EEPROM (one entry per
     * copy); {@code ackedBy}: the NetMote whose ack the NavMote got (0 if none); {@code copiesAtRelay}:
     * EXFIL copies that reached the PC intact; {@code corrupted}: at least one of them carries bytes
     * different from what the NavMote dumped.
     */
    public record LineTruth(
            int index,
            int lineSeq,
            String kind,
            int tick,
            double createdS,
            List<Integer> storedBy,
            int ackedBy,
            boolean lostInEeprom,
            int copiesAtRelay,
            boolean reached,
            boolean corrupted) {}

    /** The deployment: RelayMote position and every NetMote with its grid cell and route. */
    public record NetworkTruth(
            double gridSpacingM,
            double relayEast,
            double relayNorth,
            double backboneRangeM,
            double dumpRangeM,
            List<NodeTruth> netmotes) {}

    /** A NetMote: SerialID, grid cell, surveyed position, backbone parent and hops to the relay. */
    public record NodeTruth(int id, int col, int row, double east, double north, int parent, int hops) {}

    /**
     * Counts. {@code lossShare} = linesMissing / lines; packet counts are of intact frames in
     * capture.uart; {@code foreignPackets} are AM types the protocol does not define.
     */
    public record Summary(
            int lines,
            int linesReached,
            int linesMissing,
            double lossShare,
            int duplicateCopies,
            int corruptedLines,
            int eepromLostLines,
            int relayPackets,
            int relayFramesCorrupted,
            long relayNoiseBytes,
            int exfilPackets,
            int telemetryPackets,
            int foreignPackets,
            int listenerPackets,
            double pathIntervalS) {}
}
