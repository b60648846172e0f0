package org.netconsole.e2e.independent;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Issue 12 section 4 on the independent generator: a building loop with steel ({@link Trials#buildingSteel}),
 * our CLIs as the operator runs them (calibrate-compass on the session, K and rotation from the 75 m walk,
 * process), scored against the generator's true field and path.
 */
class IndependentDisturbanceTest {
    @TempDir
    Path dir;

    /** A step is truly disturbed when the steel turns a compass by more than 2 deg or moves |B| by 1.5 uT. */
    static boolean trulyDisturbed(double[] f) {
        return Math.abs(f[3]) > 2 || Math.abs(f[0] - 50) > 1.5;
    }

    /** The session through the operator procedure; {@code extra}: more process options. */
    static List<Operator.Row> process(Trials.Trial t, Path dir, double[] kr, String... extra) throws Exception {
        Path d = t.write(dir.resolve(t.name()));
        Path compass = d.resolve("compass.json");
        Operator.netconsole(
                        "calibrate-compass", d.resolve("relay.uart").toString(), "--refine", "-o", compass.toString())
                .ok();
        if (kr[0] == 0) {
            double[] k = IndependentDrTest.operatorK(Subject.waistNormal(), 11, dir, compass);
            kr[0] = k[0];
            kr[1] = k[1];
        }
        Path out = d.resolve("out" + String.join("", extra));
        Operator.process(d.resolve("relay.uart"), out, kr[0], kr[1], extra).ok();
        return Operator.csv(out.resolve(IndependentDrTest.label(t.sessions().get(0)) + ".csv"));
    }

    static JsonNode summary(Trials.Trial t, Path dir, String... extra) throws Exception {
        return Operator.summary(dir.resolve(t.name()).resolve("out" + String.join("", extra)));
    }

    /** {hits, false alarms, misses, truly disturbed} over the received steps after the calibration circle. */
    static int[] detection(FieldWalk w, List<Operator.Row> rows) {
        int[] r = new int[4];
        double circleEnd = w.events.get(1)[0];
        double prev = 0;
        for (Operator.Row row : rows) {
            double s = w.sAtTime((prev + row.t()) / 2);
            prev = row.t();
            if (row.t() < circleEnd || row.interpolated()) {
                continue;
            }
            boolean truly = trulyDisturbed(w.trueField(s));
            r[3] += truly ? 1 : 0;
            r[0] += truly && row.disturbed() ? 1 : 0;
            r[1] += !truly && row.disturbed() ? 1 : 0;
            r[2] += truly && !row.disturbed() ? 1 : 0;
        }
        return r;
    }

    /** RMS heading error of the received steps after the calibration circle, degrees. */
    static double headingRms(FieldWalk w, List<Operator.Row> rows) {
        double circleEnd = w.events.get(1)[0];
        double ss = 0;
        int n = 0;
        double prevT = 0;
        for (Operator.Row r : rows) {
            double s0 = w.sAtTime(prevT);
            double s1 = w.sAtTime(r.t());
            prevT = r.t();
            if (r.t() > circleEnd && !r.interpolated() && s1 - s0 > 0.2) {
                double e = Operator.wrap(r.heading() - w.path.at((s0 + s1) / 2)[2]);
                ss += e * e;
                n++;
            }
        }
        return Math.sqrt(ss / n);
    }

    /** Times of the lines a NetMote's EEPROM corrupted (the relay got other bytes than were dumped), s. */
    static List<Double> corruptedLineTimes(Trials.Trial t) {
        List<Double> out = new ArrayList<>();
        List<byte[]> lines = t.sessions().get(0).lines();
        for (long q : t.sets(0).mismatched) {
            byte[] l = lines.get((int) q);
            out.add(((l[1] & 0xFF) | (l[2] & 0xFF) << 8 | (l[3] & 0xFF) << 16) / FieldWalk.FS);
        }
        return out;
    }

    @Test
    void theBuildingLoopClosesOnItsStart() {
        double[] end = Trials.buildingPath().at(Trials.buildingPath().length());
        assertThat(Math.hypot(end[0] - Trials.START_E, end[1] - Trials.START_N)).isLessThan(0.01);
        assertThat(Operator.wrap(end[2] - 90)).isCloseTo(0, org.assertj.core.data.Offset.offset(1e-6));
        // and its steel takes the field where the walk goes to what real buildings show
        FieldWalk w = Trials.buildingWalk(Subject.waistNormal(), 1, true);
        double lo = 1e9;
        double hi = 0;
        for (double s = 0; s < w.path.length(); s += 0.1) {
            double f = w.trueField(s)[0];
            lo = Math.min(lo, f);
            hi = Math.max(hi, f);
        }
        System.out.println(String.format(Locale.ROOT, "INDEPENDENT building steel: field %.1f-%.1f uT", lo, hi));
        assertThat(lo).isBetween(10.0, 30.0);
        assertThat(hi).isBetween(60.0, 100.0);
    }

    @Test
    void cleanIndependentWalksDoNotFire() throws Exception {
        double[] kr = new double[2];
        List<Trials.Trial> trials = List.of(
                Trials.buildingTrial(Subject.waistNormal(), Network.Config.field(), 1, false),
                Trials.buildingTrial(Subject.waistNormal(), Network.Config.field(), 2, false),
                Trials.kTrial(Subject.waistNormal(), Network.Config.field(), 11),
                Trials.track(Subject.waistNormal(), 1, Network.Config.field(), 12));
        for (Trials.Trial t : trials) {
            List<Operator.Row> rows = process(t, dir, kr);
            JsonNode m = summary(t, dir).at("/sessions/0/magnetic_disturbances");
            System.out.println("INDEPENDENT clean " + t.name() + ": "
                    + m.path("disturbed_steps").asInt()
                    + " disturbed steps of " + m.path("judged_steps").asInt() + ", field "
                    + m.path("reference_field_ut")
                    + " uT (noise " + m.path("field_noise_ut") + "), dip " + m.path("reference_dip_deg") + " (noise "
                    + m.path("dip_noise_deg") + ") " + m.path("spans"));
            assertThat(m.path("judged_steps").asInt()).as(t.name()).isGreaterThan(30);
            // the only disturbed steps allowed are where a line's magnetometer bytes were corrupted in EEPROM
            // (the generator's truth: re-framed with a good CRC, a field of tens of uT off): no false alarm
            List<Double> corrupted = corruptedLineTimes(t);
            for (JsonNode sp : m.path("spans")) {
                double from = sp.path("from_s").asDouble() - 1.2;
                double to = sp.path("to_s").asDouble() + 1.2;
                assertThat(corrupted.stream().anyMatch(c -> c >= from && c <= to))
                        .as("%s: span %s", t.name(), sp)
                        .isTrue();
            }
        }
        List<Trials.Session> lb = new ArrayList<>();
        int n = 1;
        for (Subject u : List.of(Subject.lowerBackSlow(), Subject.lowerBackFast(), Subject.lowerBackShuffle())) {
            lb.add(Trials.session(Trials.NAVMOTE, n, Trials.lowerBackWalk(u, 1.0, 100 + n), false));
            n++;
        }
        Trials.Trial t = Trials.oneAfterAnother("lowerback", lb, Network.Config.lossless(), 5);
        Path d = t.write(dir.resolve("lowerback"));
        Operator.netconsole(
                        "process",
                        d.resolve("relay.uart").toString(),
                        "--out",
                        d.resolve("out").toString())
                .ok();
        for (JsonNode s : Operator.summary(d.resolve("out")).path("sessions")) {
            assertThat(s.at("/magnetic_disturbances/disturbed_steps").asInt())
                    .as(s.path("file").asText())
                    .isZero();
        }
    }

    @Test
    void steelOnTheBuildingLoopIsFlaggedAndTheStraightStretchesBridged() throws Exception {
        double[] kr = new double[2];
        double[] heading = new double[4]; // no bridge, bridge: summed over the seeds
        long bridgedSteps = 0;
        for (long seed = 1; seed <= 2; seed++) {
            Trials.Trial t = Trials.buildingTrial(Subject.waistNormal(), Network.Config.field(), seed, true);
            FieldWalk w = t.sessions().get(0).walk();
            List<Operator.Row> bridged = process(t, dir, kr);
            List<Operator.Row> kept = process(t, dir, kr, "--no-bridge");
            int[] d = detection(w, bridged);
            Operator.Figures fb = Operator.score(w, bridged);
            Operator.Figures fk = Operator.score(w, kept);
            double hb = headingRms(w, bridged);
            double hk = headingRms(w, kept);
            JsonNode md = summary(t, dir).at("/sessions/0/magnetic_disturbances");
            JsonNode spans = md.path("spans");
            System.out.println("INDEPENDENT building steel seed " + seed + " reference: field "
                    + md.path("reference_field_ut")
                    + " noise " + md.path("field_noise_ut") + " threshold " + md.path("field_threshold_ut") + ", dip "
                    + md.path("reference_dip_deg") + " noise " + md.path("dip_noise_deg") + " threshold "
                    + md.path("dip_threshold_deg"));
            System.out.println(String.format(
                    Locale.ROOT,
                    "INDEPENDENT building steel seed %d: truly disturbed %d, hits %d,"
                            + " false alarms %d, missed %d; heading RMS %.2f -> %.2f deg, path RMS %.2f -> %.2f %%,"
                            + " end %.2f -> %.2f %% (no bridge -> bridge); spans %s",
                    seed,
                    d[3],
                    d[0],
                    d[1],
                    d[2],
                    hk,
                    hb,
                    fk.rmsPct(),
                    fb.rmsPct(),
                    fk.endErrPct(),
                    fb.endErrPct(),
                    spans));
            // more than two thirds: with the forward acceleration leading the vertical, as on real lower backs, the
            // session's reference field is noisier (0.74 / 0.98 uT on seeds 1 / 2, was 0.48 / 0.57), so fewer of the
            // steel's flanks pass the threshold: hits 80 of 104 and 72 of 105 (were 85 of 102 and 85 of 105)
            assertThat(d[0]).as("hits").isGreaterThan(2 * d[3] / 3);
            assertThat(d[1]).as("false alarms").isLessThanOrEqualTo((d[0] + d[1]) / 7);
            // bridging never makes a walk worse; on seed 1 a clean reference (noise 0.41 uT since the calibration
            // circle at walking speed) flags the steel's flanks too, its spans run over 16 steps and none is bridged
            assertThat(hb).as("heading RMS").isLessThanOrEqualTo(hk);
            heading[0] += hk;
            heading[1] += hb;
            // most of this loop's steel is at corners, the jog, the door and a 14 m wall: little is bridged
            assertThat(fb.rmsPct()).as("path RMS").isLessThan(fk.rmsPct() + 0.1);
            bridgedSteps += bridged.stream().filter(Operator.Row::bridged).count();
            // the jog round the steel cabinet returns to the same heading: only the accelerometer shows it
            double jogFrom = Trials.timeAt(w, 2 * Math.PI * Trials.CIRCLE_R + 12);
            double jogTo = Trials.timeAt(w, 2 * Math.PI * Trials.CIRCLE_R + 12 + 2 * Math.PI + 3);
            for (Operator.Row r : bridged) {
                if (r.t() > jogFrom + 0.6 && r.t() < jogTo - 0.6) {
                    assertThat(r.bridged())
                            .as("a jog step at %.1f s bridged", r.t())
                            .isFalse();
                }
            }
        }
        // measured on main (its circle 2 m at 0.8 pace, tilt from raw turn rates): field noise 1.3-1.5 uT, hits
        // 64-67 of 103-105, 6-8 steps bridged a seed, heading RMS 17.0 -> 16.9 and 14.1 -> 13.9 deg; since the
        // self-consistent circle (issue 12 section 1): noise 0.41 uT, hits 85 of 101-105, heading RMS 12.9 and
        // 11.3 deg without any bridging: the flanks are flagged too and every span runs over 16 steps
        assertThat(heading[1]).as("heading RMS over the seeds, bridged").isLessThanOrEqualTo(heading[0]);
        assertThat(heading[0])
                .as("heading RMS over the seeds, without bridging")
                .isLessThan(2 * 13.5);
        System.out.println("INDEPENDENT building steel: bridged steps over the seeds " + bridgedSteps);
    }
}
