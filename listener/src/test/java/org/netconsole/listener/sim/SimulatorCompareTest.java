package org.netconsole.listener.sim;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.TreeSet;
import java.util.stream.Stream;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.netconsole.core.reassembly.SeqRange;
import org.netconsole.core.wire.Dialect;
import org.netconsole.link.compare.Compare;
import org.netconsole.link.compare.CompareReport;
import org.netconsole.link.compare.SessionComparison;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.sim.SimulationResult;
import org.netconsole.sim.output.GroundTruth;

/**
 * The compare against the simulator's ground truth, line by line: missing = stored by some NetMote
 * and no copy reached the PC intact; duplicate = more than one intact copy; mismatched = a copy
 * carries other bytes than the NavMote dumped.
 */
class SimulatorCompareTest {
    @TempDir
    Path dir;

    record Truth(TreeSet<Long> missing, TreeSet<Long> duplicates, TreeSet<Long> mismatched) {
        static Truth of(GroundTruth t) {
            TreeSet<Long> m = new TreeSet<>();
            TreeSet<Long> d = new TreeSet<>();
            TreeSet<Long> x = new TreeSet<>();
            for (GroundTruth.LineTruth l : t.lines()) {
                if (!l.storedBy().isEmpty() && l.copiesAtRelay() == 0) {
                    m.add((long) l.index());
                }
                if (l.copiesAtRelay() > 1) {
                    d.add((long) l.index());
                }
                if (l.corrupted()) {
                    x.add((long) l.index());
                }
            }
            return new Truth(m, d, x);
        }
    }

    static TreeSet<Long> expand(java.util.List<SeqRange> ranges) {
        TreeSet<Long> s = new TreeSet<>();
        ranges.forEach(r -> {
            for (long v = r.first(); v <= r.last(); v++) {
                s.add(v);
            }
        });
        return s;
    }

    static Stream<Arguments> fields() {
        return Stream.of(
                Arguments.of("straight", 1L, LossProfile.CLEAN, Dialect.TINYOS1),
                Arguments.of("straight", 2L, LossProfile.FIELD, Dialect.TINYOS1),
                Arguments.of("straight", 3L, LossProfile.HARSH, Dialect.TINYOS2),
                Arguments.of("track", 4L, LossProfile.FIELD, Dialect.TINYOS2),
                Arguments.of("track", 5L, LossProfile.HARSH, Dialect.TINYOS1),
                Arguments.of("building", 6L, LossProfile.HARSH, Dialect.TINYOS1));
    }

    /** How a compare relates to the truth. */
    enum Verdict {
        EXACT,
        EXACT_WHERE_DECIDABLE,
        WRONG
    }

    /**
     * EXACT: the three sets equal the truth. EXACT_WHERE_DECIDABLE: duplicates equal, and every
     * difference is a line the report itself marks undecidable (a corrupted line whose NAV_DUMP the
     * listener never heard is in {@code unverified}; a stored line after the last one heard is in
     * {@code notAcknowledged}), with nothing reported that the truth does not have. Else WRONG.
     */
    static Verdict verdict(SessionComparison s, Truth t) {
        TreeSet<Long> missing = expand(s.missing());
        TreeSet<Long> mism = new TreeSet<>(s.mismatched());
        boolean dups = new TreeSet<>(s.duplicates()).equals(t.duplicates());
        if (dups && missing.equals(t.missing()) && mism.equals(t.mismatched())) {
            return Verdict.EXACT;
        }
        TreeSet<Long> missedMissing = new TreeSet<>(t.missing());
        missedMissing.removeAll(missing);
        TreeSet<Long> missedMism = new TreeSet<>(t.mismatched());
        missedMism.removeAll(mism);
        boolean ok = dups
                && t.missing().containsAll(missing)
                && t.mismatched().containsAll(mism)
                && expand(s.notAcknowledged()).containsAll(missedMissing)
                && expand(s.unverified()).containsAll(missedMism);
        return ok ? Verdict.EXACT_WHERE_DECIDABLE : Verdict.WRONG;
    }

    /**
     * The figure for docs/LISTENER.md: {@code -Dlistener.sweep=N} compares N simulator captures per profile
     * (seeds 100..) and prints the verdicts; without the property it does not run.
     */
    @org.junit.jupiter.api.Test
    void sweep() throws Exception {
        String n = System.getProperty("listener.sweep");
        org.junit.jupiter.api.Assumptions.assumeTrue(n != null, "set -Dlistener.sweep=N to run the sweep");
        for (LossProfile profile : new LossProfile[] {LossProfile.CLEAN, LossProfile.FIELD, LossProfile.HARSH}) {
            java.util.Map<Verdict, Integer> count = new java.util.EnumMap<>(Verdict.class);
            StringBuilder notes = new StringBuilder();
            long lines = 0;
            for (long seed = 100; seed < 100 + Integer.parseInt(n); seed++) {
                String scenario = seed % 3 == 0 ? "track" : seed % 3 == 1 ? "straight" : "building";
                Dialect d = seed % 2 == 0 ? Dialect.TINYOS1 : Dialect.TINYOS2;
                Object[] r = compare(scenario, seed, profile, d);
                Verdict v = verdict((SessionComparison) r[0], (Truth) r[1]);
                lines += ((SessionComparison) r[0]).downloaded();
                count.merge(v, 1, Integer::sum);
                if (v != Verdict.EXACT) {
                    notes.append(String.format("  %s seed %d: %s%n", scenario, seed, v));
                }
            }
            System.out.printf(
                    "SWEEP %s: %s over %d captures, %d lines%n%s",
                    profile.name(), count, Integer.parseInt(n), lines, notes);
            assertThat(count.getOrDefault(Verdict.WRONG, 0)).isZero();
        }
    }

    @ParameterizedTest(name = "{0} seed {1} {2}")
    @MethodSource("fields")
    void compareEqualsGroundTruth(String scenario, long seed, LossProfile profile, Dialect dialect) throws Exception {
        Object[] r = compare(scenario, seed, profile, dialect);
        SessionComparison s = (SessionComparison) r[0];
        Truth t = (Truth) r[1];
        assertThat(new TreeSet<>(s.duplicates())).isEqualTo(t.duplicates());
        assertThat(expand(s.missing())).isEqualTo(t.missing());
        // a corrupted line whose every NAV_DUMP the listener missed cannot be checked: it must be
        // reported unverified; nothing else may differ, and in the clean profile everything is exact
        Verdict v = verdict(s, t);
        assertThat(v).isNotEqualTo(Verdict.WRONG);
        if (profile == LossProfile.CLEAN) {
            assertThat(v).isEqualTo(Verdict.EXACT);
        }
        TreeSet<Long> unchecked = new TreeSet<>(t.mismatched());
        unchecked.removeAll(s.mismatched());
        assertThat(expand(s.unverified())).containsAll(unchecked);
        assertThat(t.mismatched()).containsAll(s.mismatched());
        // and where each missing line was stored (GroundTruth storedBy)
        java.util.Map<Long, java.util.Set<Integer>> ours = new java.util.TreeMap<>();
        s.byNetMote()
                .forEach((n, b) -> expand(b.missingRanges())
                        .forEach(x -> ours.computeIfAbsent(x, k -> new java.util.TreeSet<>())
                                .add(n)));
        java.util.Map<Long, java.util.Set<Integer>> truth = new java.util.TreeMap<>();
        for (GroundTruth.LineTruth line : ((GroundTruth) r[2]).lines()) {
            if (t.missing().contains((long) line.index())) {
                truth.put((long) line.index(), new java.util.TreeSet<>(line.storedBy()));
            }
        }
        assertThat(ours).isEqualTo(truth);
    }

    Object[] compare(String scenario, long seed, LossProfile profile, Dialect dialect) throws Exception {
        ScenarioSpec spec = switch (scenario) {
            case "track" -> ScenarioSpec.track(1);
            case "building" -> ScenarioSpec.building();
            default -> ScenarioSpec.straight(75);
        };
        SimulationResult sim = FieldTest.run(spec, seed, profile, dialect);
        Path dir = Files.createTempDirectory(this.dir, "sim");
        Path l = Files.write(dir.resolve("listener.uart"), sim.listenerCapture());
        Path r = Files.write(dir.resolve("capture.uart"), sim.relayCapture());
        CompareReport rep = Compare.standard().run(l, r);
        assertThat(rep.sessions()).hasSize(1);
        SessionComparison s = rep.sessions().get(0);
        Truth t = Truth.of(sim.truth());
        assertThat(rep.anyMissing()).isEqualTo(!t.missing().isEmpty());
        System.out.printf(
                "%s seed %d %s: lines %d, missing %d/%d, dup %d/%d, mismatched %d/%d, unheard %d, unverified %d%n",
                scenario,
                seed,
                profile.name(),
                sim.truth().lines().size(),
                s.missingCount(),
                t.missing().size(),
                s.duplicates().size(),
                t.duplicates().size(),
                s.mismatched().size(),
                t.mismatched().size(),
                SeqRange.total(s.unheard()),
                s.unverifiedCount());
        return new Object[] {s, t, sim.truth()};
    }
}
