package org.netconsole.core.reassembly;

import java.util.List;

/**
 * What reassembly found for one session.
 *
 * @param key           the session
 * @param copies        EXFIL lines that arrived, duplicates included
 * @param received      distinct lines kept
 * @param expected      lines the session must have had: highest lineSeq seen + 1 (line 0 is the header;
 *                      lines lost after the last one received cannot be known)
 * @param missing       expected - received
 * @param missingRanges the gaps, in lineSeq order
 * @param duplicates    copies dropped because the same line was already kept (copies - received)
 * @param conflicts     lines whose copies differ byte-wise
 */
public record ReassemblyReport(
        SessionKey key,
        long copies,
        long received,
        long expected,
        long missing,
        List<SeqRange> missingRanges,
        long duplicates,
        List<Conflict> conflicts) {
    public ReassemblyReport {
        missingRanges = List.copyOf(missingRanges);
        conflicts = List.copyOf(conflicts);
    }

    /** Share of expected lines that never arrived, 0..1. */
    public double shareLost() {
        return expected == 0 ? 0 : (double) missing / expected;
    }
}
