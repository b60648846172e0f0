package org.netconsole.link.compare;

import java.util.ArrayList;
import java.util.HexFormat;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.TreeSet;
import org.netconsole.core.reassembly.SeqRange;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.link.heard.HeardLine;
import org.netconsole.link.heard.HeardSession;

/**
 * The diagnostic of the paper: what the NavMote downloaded (as the listener heard it) against what
 * reached the RelayMote. Pure: the same inputs give the same report. Definitions in docs/LISTENER.md;
 * the key ones:
 * <ul>
 *   <li>missing = heard acknowledged by a NetMote, not received. A line whose ack the listener did not
 *       hear is never called missing (it may still be on the NavMote); it shows as notAcknowledged.</li>
 *   <li>duplicate = more than one copy reached the RelayMote, counted on the relay side only: a line
 *       the NavMote sent twice because an ack was lost is not a duplicate unless two copies arrive.</li>
 *   <li>mismatched = some copy at the RelayMote differs from the bytes the NavMote sent, per lineSeq.</li>
 * </ul>
 */
public final class DumpComparison {
    private static final HexFormat HEX = HexFormat.of();

    private DumpComparison() {}

    public static List<SessionComparison> compare(
            Map<SessionKey, HeardSession> heard, Map<SessionKey, List<RelayCopy>> relay) {
        TreeSet<SessionKey> keys = new TreeSet<>(heard.keySet());
        keys.addAll(relay.keySet());
        List<SessionComparison> out = new ArrayList<>();
        for (SessionKey k : keys) {
            out.add(compareSession(
                    k, heard.getOrDefault(k, HeardSession.of(new TreeMap<>())), relay.getOrDefault(k, List.of())));
        }
        return out;
    }

    static SessionComparison compareSession(SessionKey key, HeardSession heard, List<RelayCopy> copies) {
        TreeMap<Long, List<RelayCopy>> bySeq = new TreeMap<>();
        long copyCount = 0;
        for (RelayCopy c : copies) {
            bySeq.computeIfAbsent(c.seq(), s -> new ArrayList<>(1)).add(c);
            copyCount += c.copies();
        }
        // The NavMote dumps its lines in order and sends each until a NetMote acknowledges it, so every
        // line below the highest one heard (sent or acknowledged) was stored by some NetMote, heard or not.
        long maxHeard = heard.lastSeq();
        long maxReceived = bySeq.isEmpty() ? -1 : bySeq.lastKey();

        long offered = 0;
        long downloaded = 0;
        SeqRange.Runs missing = new SeqRange.Runs();
        SeqRange.Runs unattributed = new SeqRange.Runs();
        SeqRange.Runs notAcked = new SeqRange.Runs();
        SeqRange.Runs unheard = new SeqRange.Runs();
        long inferred = 0;
        Map<Integer, long[]> perNetMote = new TreeMap<>(); // {acknowledged, exfiltrated, missing}
        Map<Integer, SeqRange.Runs> missingPerNetMote = new TreeMap<>();
        long[] offeredCount = {0};
        heard.forEach(l -> {
            if (l.offered()) {
                offeredCount[0]++;
            }
            for (Integer n : l.ackedBy().keySet()) {
                perNetMote.computeIfAbsent(n, x -> new long[3])[0]++;
            }
        });
        offered = offeredCount[0];
        for (long seq = 0; seq <= Math.max(maxHeard, maxReceived); seq++) {
            HeardLine l = heard.get(seq);
            boolean received = bySeq.containsKey(seq);
            boolean ackHeard = l != null && l.acked();
            boolean isDownloaded = ackHeard || received || seq < maxHeard || l != null && l.settled();
            if (l == null) {
                unheard.add(seq);
            }
            if (isDownloaded) {
                downloaded++;
            } else if (l != null && l.offered()) {
                notAcked.add(seq);
            }
            if (isDownloaded && !received) {
                missing.add(seq);
                if (!ackHeard) {
                    inferred++;
                }
                List<Integer> where = storedAt(heard, seq, l);
                if (where.isEmpty()) {
                    unattributed.add(seq);
                }
                for (int n : where) {
                    perNetMote.computeIfAbsent(n, x -> new long[3])[2]++;
                    missingPerNetMote
                            .computeIfAbsent(n, x -> new SeqRange.Runs())
                            .add(seq);
                }
            }
        }

        List<Long> duplicates = new ArrayList<>();
        Map<Long, Integer> duplicateCopies = new TreeMap<>();
        List<Long> mismatched = new ArrayList<>();
        List<SessionComparison.Mismatch> mismatches = new ArrayList<>();
        List<Long> unverified = new ArrayList<>();
        for (Map.Entry<Long, List<RelayCopy>> e : bySeq.entrySet()) {
            long seq = e.getKey();
            List<RelayCopy> cs = e.getValue();
            int n = cs.stream().mapToInt(RelayCopy::copies).sum();
            if (n > 1) {
                duplicates.add(seq);
                duplicateCopies.put(seq, n);
            }
            for (Integer origin :
                    new TreeSet<>(cs.stream().map(RelayCopy::origin).toList())) {
                perNetMote.computeIfAbsent(origin, x -> new long[3])[1]++;
            }
            HeardLine l = heard.get(seq);
            if (l == null || l.bytes() == null) {
                unverified.add(seq);
                continue;
            }
            byte[] sent = l.bytes();
            List<String> bad = new ArrayList<>();
            List<Integer> badOrigins = new ArrayList<>();
            for (RelayCopy c : cs) {
                if (!c.sameBytes(sent)) {
                    for (int k = 0; k < c.copies(); k++) { // one entry per copy, as they arrived
                        bad.add(HEX.formatHex(c.bytes()));
                        badOrigins.add(c.origin());
                    }
                }
            }
            if (!bad.isEmpty()) {
                mismatched.add(seq);
                mismatches.add(
                        new SessionComparison.Mismatch(seq, HEX.formatHex(sent), bad, badOrigins, n - bad.size()));
            }
        }

        Map<Integer, SessionComparison.NetMoteBreakdown> byNetMote = new TreeMap<>();
        perNetMote.forEach((n, c) -> byNetMote.put(
                n,
                new SessionComparison.NetMoteBreakdown(
                        c[0],
                        c[1],
                        c[2],
                        missingPerNetMote.getOrDefault(n, new SeqRange.Runs()).build())));
        return new SessionComparison(
                key,
                offered,
                downloaded,
                bySeq.size(),
                copyCount,
                missing.build(),
                inferred,
                unattributed.build(),
                duplicates,
                duplicateCopies,
                mismatched,
                mismatches,
                SeqRange.runs(unverified),
                unheard.build(),
                notAcked.build(),
                byNetMote,
                !heard.isEmpty(),
                !copies.isEmpty());
    }

    /**
     * Where a line was stored, as far as the listener can tell: the NetMotes heard acknowledging it;
     * else the NetMote its last NAV_DUMP heard went to (the NavMote moved on, so that one answered);
     * else, when the listener heard nothing of it, the NetMote of its nearest heard neighbours if
     * both sides agree (the NavMote keeps one NetMote until the stream breaks); else none.
     */
    static List<Integer> storedAt(HeardSession heard, long seq, HeardLine l) {
        if (l != null) {
            return storeOf(l);
        }
        HeardLine below = heard.before(seq);
        HeardLine above = below == null ? null : heard.after(seq);
        if (below == null || above == null) {
            return List.of();
        }
        List<Integer> a = storeOf(below);
        List<Integer> b = storeOf(above);
        return a.size() == 1 && a.equals(b) ? a : List.of();
    }

    private static List<Integer> storeOf(HeardLine l) {
        if (l.acked()) {
            return List.copyOf(l.ackedBy().keySet());
        }
        if (!l.destinations().isEmpty()) {
            int d = l.destinations().get(l.destinations().size() - 1);
            if (d >= 1 && d <= 9999) {
                return List.of(d);
            }
        }
        return List.of();
    }
}
