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
import org.netconsole.core.wire.Dialect;
import org.netconsole.listener.compare.Compare;
import org.netconsole.listener.compare.CompareReport;
import org.netconsole.listener.compare.LineRange;
import org.netconsole.listener.compare.SessionComparison;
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

    static TreeSet<Long> expand(java.util.List<LineRange> ranges) {
        TreeSet<Long> s = new TreeSet<>();
        ranges.forEach(r -> {
            for (long v = r.from(); v <= r.to(); v++) {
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

    /**
     * The figure for docs/LISTENER.md: {@code -Dlistener.sweep=N} compares N simulator captures per profile
     * (seeds 100..) and prints how many equal the truth exactly; without the property it does not run.
     */
    @org.junit.jupiter.api.Test
    void sweep() throws Exception {
        String n = System.getProperty("listener.sweep");
        org.junit.jupiter.api.Assumptions.assumeTrue(n != null, "set -Dlistener.sweep=N to run the sweep");
        for (LossProfile profile : new LossProfile[] {LossProfile.CLEAN, LossProfile.FIELD, LossProfile.HARSH}) {
            int exact = 0;
            int total = 0;
            long lines = 0;
            StringBuilder misses = new StringBuilder();
            for (long seed = 100; seed < 100 + Integer.parseInt(n); seed++) {
                String scenario = seed % 3 == 0 ? "track" : seed % 3 == 1 ? "straight" : "building";
                Dialect d = seed % 2 == 0 ? Dialect.TINYOS1 : Dialect.TINYOS2;
                try {
                    compareEqualsGroundTruth(scenario, seed, profile, d);
                    exact++;
                } catch (AssertionError e) {
                    misses.append(String.format("  %s seed %d: %s%n", scenario, seed,
                            e.getMessage().lines().findFirst().orElse("")));
                }
                total++;
            }
            System.out.printf("SWEEP %s: %d of %d captures equal the truth exactly%n%s", profile.name(), exact, total, misses);
        }
    }

    @ParameterizedTest(name = "{0} seed {1} {2}")
    @MethodSource("fields")
    void compareEqualsGroundTruth(String scenario, long seed, LossProfile profile, Dialect dialect) throws Exception {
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
        System.out.printf("%s seed %d %s: lines %d, missing %d/%d, dup %d/%d, mismatched %d/%d, unheard %d, unverified %d%n",
                scenario, seed, profile.name(), sim.truth().lines().size(), s.missingCount(), t.missing().size(),
                s.duplicates().size(), t.duplicates().size(), s.mismatched().size(), t.mismatched().size(),
                LineRange.total(s.unheard()), s.unverified());
        assertThat(new TreeSet<>(s.duplicates())).isEqualTo(t.duplicates());
        assertThat(expand(s.missing())).isEqualTo(t.missing());
        assertThat(new TreeSet<>(s.mismatched())).isEqualTo(t.mismatched());
        assertThat(rep.anyMissing()).isEqualTo(!t.missing().isEmpty());
    }
}
