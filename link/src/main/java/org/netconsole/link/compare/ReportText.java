package org.netconsole.link.compare;

import java.util.List;
import java.util.Map;
import java.util.stream.Collectors;
import org.netconsole.core.reassembly.SeqRange;
import org.netconsole.link.cli.types.Plural;
import org.netconsole.link.dump.PacketSummaries;

/** The compare report for a person: one block per session, every count with what it counts. */
public final class ReportText {
    /** Ranges and lists longer than this are cut with a count of the rest (the JSON has them all). */
    private static final int SHOW = 12;

    private ReportText() {}

    public static String format(CompareReport r) {
        StringBuilder b = new StringBuilder();
        b.append(String.format(
                "listener: %s (%s, %s, %s)%n",
                r.listenerInput().name(),
                r.listenerInput().format(),
                Plural.of(r.listenerInput().packets(), "packet"),
                Plural.of(r.listenerInput().used(), "dump packet")));
        b.append(String.format(
                "relay:    %s (%s, %s, %d EXFIL)%n",
                r.relayInput().name(),
                r.relayInput().format(),
                Plural.of(r.relayInput().packets(), "packet"),
                r.relayInput().used()));
        for (CompareReport.InputSummary in : List.of(r.listenerInput(), r.relayInput())) {
            if (in.rejectedLines() > 0) {
                b.append(String.format(
                        "  %s: %s rejected (damaged)%n", in.name(), Plural.of(in.rejectedLines(), "dump line")));
            }
            for (org.netconsole.link.record.RecordingGap gap : in.gaps()) {
                b.append(String.format(
                        "  %s: RECORDING GAP: %s; lines in it were received but not recorded%n",
                        in.name(), gap.describe()));
            }
        }
        for (SessionComparison s : r.sessions()) {
            b.append(System.lineSeparator());
            b.append(String.format(
                    "NavMote %s session %d%n",
                    PacketSummaries.id(s.key().navmote()), s.key().session()));
            if (!s.listenerHeard()) {
                b.append("  (the listener heard nothing of this session: nothing can be called missing)\n");
            }
            b.append(String.format(
                    "  offered %d, downloaded %d, received %d (%s)%n",
                    s.offered(), s.downloaded(), s.received(), Plural.of(s.copies(), "copy", "copies")));
            b.append(String.format("  missing      %s%s%n", Plural.of(s.missingCount(), "line"), list(s.missing())));
            if (s.missingInferred() > 0) {
                b.append(String.format(
                        "               (%d of them with no ack heard: the NavMote was heard moving on)%n",
                        s.missingInferred()));
            }
            b.append(String.format(
                    "  duplicates   %s%s%n", Plural.of(s.duplicates().size(), "line"), list(s.duplicates())));
            b.append(String.format(
                    "  mismatched   %s%s%n", Plural.of(s.mismatched().size(), "line"), list(s.mismatched())));
            if (!s.unverified().isEmpty()) {
                b.append(String.format(
                        "  unverified   %s received whose NAV_DUMP the listener did not hear%s%n",
                        Plural.of(s.unverifiedCount(), "line"), list(s.unverified())));
            }
            if (!s.unheard().isEmpty()) {
                b.append(String.format(
                        "  unheard      %s the listener heard nothing of%s%n",
                        Plural.of(SeqRange.total(s.unheard()), "line"), list(s.unheard())));
            }
            if (!s.notAcknowledged().isEmpty()) {
                b.append(String.format(
                        "  not acked    %s offered, no ack heard, not received%s%n",
                        Plural.of(SeqRange.total(s.notAcknowledged()), "line"), list(s.notAcknowledged())));
            }
            if (!s.byNetMote().isEmpty()) {
                b.append("  NetMote   acked  exfil  missing\n");
                for (Map.Entry<Integer, SessionComparison.NetMoteBreakdown> e :
                        s.byNetMote().entrySet()) {
                    SessionComparison.NetMoteBreakdown n = e.getValue();
                    b.append(String.format(
                            "  %7d %7d %6d %8d%s%n",
                            e.getKey(), n.acknowledged(), n.exfiltrated(), n.missing(), list(n.missingRanges())));
                }
            }
        }
        b.append(System.lineSeparator());
        b.append(
                r.anyMissing()
                        ? String.format("%s missing%n", Plural.of(r.totalMissing(), "line"))
                        : "nothing missing\n");
        return b.toString();
    }

    private static String list(List<?> items) {
        if (items.isEmpty()) {
            return "";
        }
        String shown = items.stream().limit(SHOW).map(Object::toString).collect(Collectors.joining(", "));
        return ": " + shown + (items.size() > SHOW ? ", ... (" + (items.size() - SHOW) + " more)" : "");
    }
}
