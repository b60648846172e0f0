package org.netconsole.core.reassembly;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.netconsole.core.msg.Line;

class ReassemblerTest {

    private static Line sample(int tick, int az) {
        return new Line.Sample(Line.SampleKind.RAW, tick, 0, 0, az, 0, 0, 0);
    }

    @Test
    void groupsBySessionOrdersAndFindsGaps() {
        Reassembler r = new Reassembler();
        r.add(0x8002, 1, 0, new Line.Header(0, 0x8002, 3000, 0, 0, 0));
        r.add(0x8001, 4, 2, sample(2, 1));
        r.add(0x8001, 4, 0, new Line.Header(0, 0x8001, 3000, 0, 0, 0));
        r.add(0x8001, 4, 5, sample(5, 1));
        r.add(0x8001, 4, 1, sample(1, 1));
        List<SessionLines> s = r.finish();
        assertThat(s)
                .extracting(SessionLines::key)
                .containsExactly(new SessionKey(0x8001, 4), new SessionKey(0x8002, 1));
        SessionLines a = s.get(0);
        assertThat(a.seq()).containsExactly(0, 1, 2, 5);
        assertThat(a.header()).isPresent();
        ReassemblyReport rep = a.report();
        assertThat(rep.expected()).isEqualTo(6);
        assertThat(rep.received()).isEqualTo(4);
        assertThat(rep.missingRanges()).containsExactly(new SeqRange(3, 4));
        assertThat(rep.shareLost()).isEqualTo(2.0 / 6);
    }

    @Test
    void implausibleLinesBecomeMissingLinesNextToTheLostOnes() {
        Reassembler r = new Reassembler();
        r.add(0x8001, 4, 0, new Line.Header(0, 0x8001, 3000, 0, 0, 0));
        for (int seq : new int[] {1, 2, 5, 6, 7, 8}) {
            r.add(0x8001, 4, seq, sample(seq, seq == 2 || seq == 7 ? -24000 : 1000)); // 2 next to the hole 3-4
        }
        SessionLines a = r.finish().get(0);
        assertThat(a.implausibleSeqs()).containsExactly(2L, 7L);
        SessionLines seen = a.implausibleAsLost();
        assertThat(seen.seq()).containsExactly(0, 1, 5, 6, 8);
        assertThat(seen.report().missingRanges()).containsExactly(new SeqRange(2, 4), new SeqRange(7, 7));
        assertThat(seen.report().missing()).isEqualTo(4);
        assertThat(seen.report().received()).isEqualTo(5);
        assertThat(seen.report().expected()).isEqualTo(9);
        assertThat(a.report().missing()).isEqualTo(2); // the reassembly's own report is unchanged
        assertThat(seen.implausibleAsLost()).isSameAs(seen);
    }

    @Test
    void implausibleAndEventLinesAcrossTheScanSeamsAreThoseOfEveryLine() {
        // the scan goes 64 lines a call: implausible lines on both sides of its seams, at the ends, and events
        Reassembler r = new Reassembler();
        r.add(0x8001, 4, 0, new Line.Header(0, 0x8001, 3000, 0, 0, 0));
        java.util.Set<Integer> bad = java.util.Set.of(1, 63, 64, 65, 127, 128, 200, 299);
        java.util.Set<Integer> events = java.util.Set.of(100, 191, 192, 298);
        for (int seq = 1; seq < 300; seq++) {
            r.add(
                    0x8001,
                    4,
                    seq,
                    events.contains(seq) ? new Line.Event(seq, 1) : sample(seq, bad.contains(seq) ? -24000 : 1000));
        }
        SessionLines a = r.finish().get(0);
        List<Long> expected = new ArrayList<>();
        for (int i = 0; i < a.size(); i++) {
            if (a.lines().get(i) instanceof Line.Sample x && !x.readable()) {
                expected.add(a.seq()[i]);
            }
        }
        assertThat(expected).hasSize(bad.size());
        List<Integer> eventLines = new ArrayList<>();
        for (int i = 0; i < a.size(); i++) {
            if (a.kind(i) == 'E') {
                eventLines.add(i);
            }
        }
        List<Integer> found = new ArrayList<>();
        for (int i = a.nextEvent(0); i >= 0; i = a.nextEvent(i + 1)) {
            found.add(i);
        }
        assertThat(found).isEqualTo(eventLines).hasSize(events.size());
        assertThat(a.nextEvent(a.size())).isEqualTo(-1);
        assertThat(a.implausibleSeqs()).isEqualTo(expected);
        SessionLines seen = a.implausibleAsLost(a.implausibleSeqs());
        SessionLines own = a.implausibleAsLost();
        assertThat(seen.seq()).isEqualTo(own.seq());
        assertThat(seen.lines()).isEqualTo(own.lines());
        assertThat(seen.report()).isEqualTo(own.report());
        assertThat(seen.seq()).hasSize(300 - bad.size());
    }

    @Test
    @org.junit.jupiter.api.Timeout(20)
    void everyCopyIsFoundHoweverManyLinesShareItsLineSeq() {
        // the index probes a lineSeq's own run of slots first, then anywhere: 3,000 lines claiming lineSeq 5 (a NavMote
        // gone wrong) and a session's wraps, each line's copies arriving among the others'
        for (int[] shape : new int[][] {{3000, 0}, {200_000, 1}}) {
            List<Line> lines = new ArrayList<>();
            for (int i = 0; i < shape[0]; i++) {
                lines.add(sample(shape[1] == 0 ? 100 * i : i, 1000 + i % 977));
            }
            Reassembler once = new Reassembler();
            Reassembler thrice = new Reassembler(shape[0]);
            for (int i = 0; i < lines.size(); i++) {
                int seq = shape[1] == 0 ? 5 : i & 0xFFFF;
                once.add(0x8001, 4, seq, lines.get(i));
                thrice.add(0x8001, 4, seq, lines.get(i));
                if (i >= 2) { // the copies of the line two before
                    thrice.add(0x8001, 4, shape[1] == 0 ? 5 : (i - 2) & 0xFFFF, lines.get(i - 2));
                    thrice.add(0x8001, 4, shape[1] == 0 ? 5 : (i - 2) & 0xFFFF, lines.get(i - 2));
                }
            }
            SessionLines a = once.finish().get(0);
            SessionLines b = thrice.finish().get(0);
            assertThat(b.seq()).isEqualTo(a.seq());
            assertThat(b.lines()).isEqualTo(a.lines());
            assertThat(b.report().received()).isEqualTo(a.report().received());
            assertThat(b.report().copies()).isEqualTo(a.report().copies() + 2L * (shape[0] - 2));
            assertThat(b.report().duplicates()).isEqualTo(a.report().duplicates() + 2L * (shape[0] - 2));
        }
    }

    @Test
    void duplicatesDropAndConflictsGoToTheMajorityOrTheFirst() {
        Reassembler r = new Reassembler();
        r.add(1, 0, 0, sample(0, 5));
        r.add(1, 0, 0, sample(0, 5)); // plain duplicate
        r.add(1, 0, 1, sample(1, 7)); // first copy, outvoted
        r.add(1, 0, 1, sample(1, 8));
        r.add(1, 0, 1, sample(1, 8));
        r.add(1, 0, 2, sample(2, 9)); // tie: the first wins
        r.add(1, 0, 2, sample(2, 10));
        SessionLines s = r.finish().get(0);
        assertThat(s.lines()).containsExactly(sample(0, 5), sample(1, 8), sample(2, 9));
        assertThat(s.report().duplicates()).isEqualTo(4);
        assertThat(s.report().conflicts())
                .containsExactly(new Conflict(1, 3, 2, 2, true), new Conflict(2, 2, 2, 1, false));
    }

    @Test
    void unwrapsLineSeqAcrossSeveralWrapsInAnyArrivalOrder() {
        int n = 200_000; // three wraps
        List<int[]> arrivals = new ArrayList<>();
        Random rnd = new Random(1);
        for (int i = 0; i < n; i++) {
            if (rnd.nextDouble() < 0.05 || (i > 70_000 && i < 70_300)) {
                continue; // lost, including a long run right after a wrap
            }
            arrivals.add(new int[] {i, 2 * i}); // seq, tick
            if (rnd.nextDouble() < 0.02) {
                arrivals.add(new int[] {i, 2 * i});
            }
        }
        Collections.shuffle(arrivals, rnd);
        Reassembler r = new Reassembler();
        for (int[] a : arrivals) {
            r.add(0x8001, 1, a[0] & 0xFFFF, sample(a[1], 0));
        }
        SessionLines s = r.finish().get(0);
        for (int i = 0; i < s.size(); i++) {
            assertThat(s.lines().get(i).tick()).isEqualTo(2 * s.seq()[i]);
        }
        assertThat(s.report().conflicts()).isEmpty();
        assertThat(s.report().received() + s.report().missing())
                .isEqualTo(s.report().expected());
        assertThat(s.report().missingRanges()).contains(new SeqRange(70_001, 70_299));
    }

    @Test
    void aCapacityHintChangesNothingBelowOrBeyondIt() {
        // copies of three sessions, shuffled, with duplicates and conflicting variants
        Random rnd = new Random(7);
        List<int[]> copies = new ArrayList<>();
        for (int session = 1; session <= 3; session++) {
            for (int seq = 0; seq < 3000; seq++) {
                for (int c = rnd.nextInt(3); c >= 0; c--) {
                    copies.add(new int[] {session, seq, rnd.nextInt(50) == 0 ? 7 : 1});
                }
            }
        }
        Collections.shuffle(copies, rnd);
        List<SessionLines> plain = feed(new Reassembler(), copies);
        for (long hint : new long[] {-1, 0, 100, 2999, 3000, 100_000}) {
            List<SessionLines> hinted = feed(new Reassembler(hint), copies);
            assertThat(hinted).hasSameSizeAs(plain);
            for (int i = 0; i < plain.size(); i++) {
                assertThat(hinted.get(i).key()).isEqualTo(plain.get(i).key());
                assertThat(hinted.get(i).lines()).isEqualTo(plain.get(i).lines());
                assertThat(hinted.get(i).seq()).isEqualTo(plain.get(i).seq());
                assertThat(hinted.get(i).report()).isEqualTo(plain.get(i).report());
            }
        }
        assertThat(plain.get(0).seq()).hasSize(3000);
    }

    private static List<SessionLines> feed(Reassembler r, List<int[]> copies) {
        for (int[] c : copies) {
            r.add(0x8001, c[0], c[1], sample(c[1] * 4, c[2]));
        }
        return r.finish();
    }

    @Test
    void floorIsMathFloorAsALong() {
        Random r = new Random(3);
        List<Double> xs = new ArrayList<>(List.of(0.0, -0.0, 0.5, -0.5, 1.0, -1.0, 65535.999, -65536.0, 1e15 + 0.5));
        for (int k = 0; k < 10_000; k++) {
            xs.add((r.nextDouble() - 0.5) * (k % 2 == 0 ? 10 : 1e12));
            xs.add((double) (r.nextInt(2_000_000) - 1_000_000)); // whole numbers
        }
        for (double x : xs) {
            assertThat(Reassembler.floor(x)).as("floor(%s)", x).isEqualTo((long) Math.floor(x));
        }
    }

    @Test
    void theKeysSortAsArraysSortSortsThem() {
        Random r = new Random(13);
        for (int trial = 0; trial < 60; trial++) {
            int n = trial < 5 ? trial * 1000 : Reassembler.RADIX_FROM - 10 + r.nextInt(40_000);
            long[] keys = new long[n];
            for (int i = 0; i < n; i++) {
                keys[i] = switch (trial % 4) {
                    case 0 -> (long) (r.nextInt(1 << 24)) << 24 | i; // ticks above arrival indices
                    case 1 -> (long) (i / 3 + r.nextInt(50)) << 24 | i; // nearly in order, NetMotes interleaved
                    case 2 -> r.nextLong() >>> 1; // any non-negative
                    default -> r.nextInt(5); // ties
                };
            }
            if (trial == 7) {
                keys[n / 2] = -1; // a negative key: the comparison sort
            }
            long[] expected = keys.clone();
            java.util.Arrays.sort(expected);
            Reassembler.sortKeys(keys);
            assertThat(keys).as("trial %d", trial).containsExactly(expected);
        }
    }
}
