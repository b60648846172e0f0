package org.netconsole.core.step;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.netconsole.core.msg.Line;

/** The columns give back exactly the records that went in: results must not change with the representation. */
class ExtremumColumnsTest {
    /** Extremum lines and raw lines (the extractor's two formulas), random values over the whole 16-bit range. */
    private static List<Extremum> fromLines(long seed) {
        SplittableRandom rnd = new SplittableRandom(seed);
        List<Line> lines = new ArrayList<>();
        long[] seq = new long[8000];
        for (int i = 0; i < seq.length; i++) {
            seq[i] = i;
            short[] v = new short[6];
            for (int c = 0; c < 6; c++) {
                v[c] = (short) rnd.nextInt(-32768, 32768);
            }
            for (int c = 0; c < 3; c++) {
                v[c] = (short) rnd.nextInt(-1500, 1500); // accelerations the sensor can report, mg
            }
            Line.SampleKind kind =
                    i < 4000 ? (i % 2 == 0 ? Line.SampleKind.MAX : Line.SampleKind.MIN) : Line.SampleKind.RAW;
            lines.add(new Line.Sample(kind, i + 1, v[0], v[1], v[2], v[3], v[4], v[5]));
        }
        return ExtremumExtractor.extract(lines, seq);
    }

    @Test
    void extremaFromLinesComeBackBitForBit() {
        List<Extremum> in = fromLines(7);
        assertThat(in).hasSizeGreaterThan(4500).anyMatch(e -> e.tick() > 4000); // both formulas
        ExtremumColumns c = ExtremumColumns.copyOf(in);
        assertThat(c).containsExactlyElementsOf(in);
        for (int i = 0; i < in.size(); i++) {
            Extremum e = in.get(i);
            assertThat(c.tick(i)).isEqualTo(e.tick());
            assertThat(c.seq(i)).isEqualTo(e.seq());
            assertThat(c.max(i)).isEqualTo(e.max());
            assertThat(Double.doubleToRawLongBits(c.az(i))).isEqualTo(Double.doubleToRawLongBits(e.az()));
            assertThat(Double.doubleToRawLongBits(c.mx(i))).isEqualTo(Double.doubleToRawLongBits(e.mx()));
            assertThat(c.accelerationPlausible(i)).isEqualTo(e.accelerationPlausible());
        }
    }

    @Test
    void valuesThatAreNoWholeUnitsAreKeptAsDoubles() {
        List<Extremum> in = List.of(
                new Extremum(true, 1, 5, 9.0, -0.0, 12.5, Double.NaN, 1e300, 0.1),
                new Extremum(false, 9, 6, -0.0, 0.0, 7.25, 3.0, -1e-300, Double.MIN_VALUE),
                new Extremum(true, 17, 7L + Integer.MAX_VALUE * 3L, 0.0, 1.0, 2.0, 3.0, 4.0, 5.0));
        ExtremumColumns c = ExtremumColumns.copyOf(in);
        assertThat(c).containsExactlyElementsOf(in); // record equality tells -0.0 from 0.0, NaN from NaN
        assertThat(c.seq(2)).isEqualTo(7L + Integer.MAX_VALUE * 3L);
    }

    @Test
    void stepPairsShareTheirColumns() {
        List<Extremum> in = fromLines(3).subList(0, 2000);
        ExtremumColumns.Builder b = new ExtremumColumns.Builder(0); // grows
        in.forEach(b::add);
        ExtremumColumns both = b.build();
        ExtremumColumns max = both.everyOther(0);
        ExtremumColumns min = both.everyOther(1);
        for (int i = 0; i < 1000; i++) {
            assertThat(max.get(i)).isEqualTo(in.get(2 * i));
            assertThat(min.get(i)).isEqualTo(in.get(2 * i + 1));
        }
        assertThat(ExtremumColumns.pairs(max, min)).containsExactlyElementsOf(in);
        assertThat(ExtremumColumns.pairs(List.copyOf(max), List.copyOf(min))).containsExactlyElementsOf(in);
        assertThat(new DetectedSteps(max, min, 0, java.util.Map.of()).maxima()).isSameAs(max);
        assertThatThrownBy(() -> b.add(in.get(0))).isInstanceOf(IllegalStateException.class);
        assertThatThrownBy(() -> max.get(1000)).isInstanceOf(IndexOutOfBoundsException.class);
    }

    @Test
    void aBuilderWithRoomLeftBuildsTheSameColumns() {
        List<Extremum> in = fromLines(9);
        // room for an eighth more (kept, not copied away) and for far more (trimmed), and the exact size
        for (int capacity : new int[] {in.size() + in.size() / 9, 3 * in.size(), in.size()}) {
            ExtremumColumns.Builder b = new ExtremumColumns.Builder(capacity);
            in.forEach(b::add);
            ExtremumColumns c = b.build();
            assertThat(c).as("capacity %d", capacity).containsExactlyElementsOf(in);
            for (int i = 0; i < in.size(); i++) {
                assertThat(c.seq(i)).isEqualTo(in.get(i).seq());
                assertThat(c.tick(i)).isEqualTo(in.get(i).tick());
            }
            ExtremumColumns odd = c.size() % 2 == 0 ? c : ExtremumColumns.copyOf(in.subList(0, in.size() - 1));
            ExtremumColumns minima = odd.everyOther(1);
            for (int i = 0; i < minima.size(); i++) {
                assertThat(minima.get(i)).isEqualTo(in.get(2 * i + 1));
            }
        }
    }
}
