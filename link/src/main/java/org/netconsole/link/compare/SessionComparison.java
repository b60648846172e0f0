package org.netconsole.link.compare;

import java.util.List;
import java.util.Map;
import org.netconsole.core.reassembly.SeqRange;
import org.netconsole.core.reassembly.SessionKey;

/**
 * The compare of one (navmote, session); immutable. Exact definitions in docs/LISTENER.md.
 *
 * @param key              the session
 * @param offered          distinct lines the listener heard the NavMote send (NAV_DUMP)
 * @param downloaded       distinct lines stored by some NetMote: a NAV_DUMP_ACK was heard, a copy reached
 *                         the RelayMote, or the NavMote was heard sending a later line (it dumps in order
 *                         and moves on only once a line is acknowledged)
 * @param received         distinct lines that reached the RelayMote
 * @param copies           EXFIL copies that reached the RelayMote
 * @param missing          downloaded, never received at the RelayMote
 * @param missingInferred  of the missing lines, those whose ack the listener did not hear (downloaded because
 *                         the NavMote was heard moving on past them)
 * @param missingUnattributed missing lines the listener cannot place on a NetMote
 * @param duplicates       received at the RelayMote more than once (lineSeq, ascending)
 * @param duplicateCopies  for each duplicate, how many copies arrived
 * @param mismatched       received with bytes that differ from what the NavMote sent (lineSeq, ascending)
 * @param mismatches       details of each mismatched line
 * @param unverified       received, but the listener never heard the NAV_DUMP, so the bytes cannot be checked
 * @param unheard          received at the RelayMote, but the listener heard neither NAV_DUMP nor ack: its own losses
 * @param notAcknowledged  heard offered, no ack heard, not received, and no later line heard: still on the
 *                         NavMote, or an ack the listener did not hear
 * @param byNetMote        per NetMote: what it was heard storing and where the missing lines were stored
 * @param listenerHeard    the listener heard anything of this session
 * @param relayHeard       anything of this session reached the RelayMote
 */
public record SessionComparison(
        SessionKey key,
        long offered,
        long downloaded,
        long received,
        long copies,
        List<SeqRange> missing,
        long missingInferred,
        List<SeqRange> missingUnattributed,
        List<Long> duplicates,
        Map<Long, Integer> duplicateCopies,
        List<Long> mismatched,
        List<Mismatch> mismatches,
        List<SeqRange> unverified,
        List<SeqRange> unheard,
        List<SeqRange> notAcknowledged,
        Map<Integer, NetMoteBreakdown> byNetMote,
        boolean listenerHeard,
        boolean relayHeard) {
    public SessionComparison {
        missing = List.copyOf(missing);
        missingUnattributed = List.copyOf(missingUnattributed);
        duplicates = List.copyOf(duplicates);
        duplicateCopies = java.util.Collections.unmodifiableMap(new java.util.TreeMap<>(duplicateCopies));
        mismatched = List.copyOf(mismatched);
        mismatches = List.copyOf(mismatches);
        unverified = List.copyOf(unverified);
        unheard = List.copyOf(unheard);
        notAcknowledged = List.copyOf(notAcknowledged);
        byNetMote = java.util.Collections.unmodifiableMap(new java.util.TreeMap<>(byNetMote));
    }

    public long unverifiedCount() {
        return SeqRange.total(unverified);
    }

    public long missingCount() {
        return SeqRange.total(missing);
    }

    /**
     * One line whose bytes at the RelayMote differ from the NavMote's.
     *
     * @param seq      unwrapped lineSeq
     * @param sent     hex of the 16 bytes the NavMote sent (as the listener heard them)
     * @param received hex of each differing copy that reached the RelayMote
     * @param origins  the NetMote each differing copy came from
     * @param goodCopies copies that did match
     */
    public record Mismatch(long seq, String sent, List<String> received, List<Integer> origins, int goodCopies) {
        public Mismatch {
            received = List.copyOf(received);
            origins = List.copyOf(origins);
        }
    }

    /**
     * One NetMote's part in the session.
     *
     * @param acknowledged lines it was heard acknowledging
     * @param exfiltrated  distinct lines whose copy at the RelayMote came from its EEPROM
     * @param missing      of the lines it acknowledged, those that never reached the RelayMote
     * @param missingRanges the same as ranges
     */
    public record NetMoteBreakdown(long acknowledged, long exfiltrated, long missing, List<SeqRange> missingRanges) {
        public NetMoteBreakdown {
            missingRanges = List.copyOf(missingRanges);
        }
    }
}
