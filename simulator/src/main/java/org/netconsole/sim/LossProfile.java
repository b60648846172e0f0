package org.netconsole.sim;

/**
 * How much goes wrong between the NavMote and the PC. Three named profiles match the accuracy
 * targets of issue 3: {@link #CLEAN} (nothing lost), {@link #FIELD} (about 2 % of lines lost at the
 * relay, duplicates, a few bad frames and noise) and {@link #HARSH} (about 5 % lost, one 40-line
 * EEPROM gap, more duplicates, lines corrupted in EEPROM and re-framed with a valid CRC, more noise).
 *
 * @param name                 profile name
 * @param dumpLoss             extra loss of NAV_DUMP packets on top of the distance model (only causes
 *                             retransmissions, never lost lines)
 * @param ackLoss              probability that the NAV_DUMP_ACK of a stored line is lost: the NavMote
 *                             sends the line again (to the same or another NetMote): duplicates
 * @param eepromGaps           number of contiguous blocks of stored lines lost in a NetMote's EEPROM
 * @param eepromGapLines       lines per such block
 * @param eepromCorruptPerMille stored lines per 1000 whose bytes are corrupted in EEPROM (a bit flips
 *                             in the channel data); they are exfiltrated with a valid CRC
 * @param exfilLossPerHop      probability that a packet is lost on one backbone hop (after the
 *                             link-level retries failed: a CLR reset of the basic service cell)
 * @param exfilDupPerHop       probability that a packet is forwarded twice on a hop (its ACK was lost)
 * @param uartCorruptFrames    fraction of frames the RelayMote UART corrupts (bit errors, overruns)
 * @param uartNoisePerMinute   bursts of line noise between frames per minute of capture
 * @param truncatedEnds        the capture starts in the middle of a frame and ends in the middle of one
 *                             (it was started and stopped while the RelayMote was sending)
 * @param foreignPerMinute     packets of AM types this protocol does not define that the RelayMote
 *                             forwards too (routing traffic of the backbone), per minute
 * @param listenerLoss         fraction of dump traffic the Listener base station misses
 */
public record LossProfile(
        String name,
        double dumpLoss,
        double ackLoss,
        int eepromGaps,
        int eepromGapLines,
        double eepromCorruptPerMille,
        double exfilLossPerHop,
        double exfilDupPerHop,
        double uartCorruptFrames,
        double uartNoisePerMinute,
        boolean truncatedEnds,
        double listenerLoss,
        double foreignPerMinute) {

    public static final LossProfile CLEAN = new LossProfile("clean", 0, 0, 0, 0, 0, 0, 0, 0, 0, false, 0, 0);
    public static final LossProfile FIELD =
            new LossProfile("field", 0.03, 0.02, 0, 0, 0, 0.006, 0.002, 0.005, 2, true, 0.01, 0.5);
    public static final LossProfile HARSH =
            new LossProfile("harsh", 0.06, 0.05, 1, 40, 2, 0.014, 0.006, 0.012, 6, true, 0.03, 2);

    public static LossProfile byName(String name) {
        return switch (name.toLowerCase()) {
            case "clean" -> CLEAN;
            case "field" -> FIELD;
            case "harsh" -> HARSH;
            default ->
                throw new IllegalArgumentException(
                        "unknown loss profile '" + name + "' (expected clean, field or harsh)");
        };
    }
}
