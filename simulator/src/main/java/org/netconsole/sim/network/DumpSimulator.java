package org.netconsole.sim.network;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.function.DoubleFunction;
import org.netconsole.core.msg.Message;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.Rng;
import org.netconsole.sim.firmware.NavLine;
import org.netconsole.sim.site.Deployment;
import org.netconsole.sim.site.Vec2;

/**
 * The NavMote side of the opportunistic dump (paper section III-B.2): while it holds lines that no
 * NetMote has acknowledged, it pings; every NetMote in range answers with its free EEPROM space and
 * the link quality; the NavMote dumps line by line, in order, to the best one, each line
 * acknowledged. Three missed acks in a row end the dump stream and the NavMote pings again, so it
 * moves on to another NetMote as the subject walks. A stored line whose ack is lost is sent again:
 * that is how duplicates arise, on one NetMote or across two.
 */
public final class DumpSimulator {
    /** Line time on the CC1000 at 38.4 kBaud: a 36-byte NAV_DUMP, its ack and EEPROM write, ~40 ms. */
    public static final double LINE_TIME_S = 0.040;
    /** Interval between pings while no NetMote answers. */
    public static final double PING_INTERVAL_S = 1.0;
    /** Consecutive missed acks after which the dump stream is considered interrupted. */
    public static final int MAX_MISSES = 3;
    /**
     * After the session the subject waits by the last NetMote while the NavMote dumps the rest; it
     * gives up when no line has been acknowledged for this long (no NetMote in range).
     */
    public static final double GIVE_UP_S = 120;
    /** MICA2 EEPROM logger: 512 kB of 16-byte lines. */
    public static final int EEPROM_LINES = 32768;
    /** 9-V lithium battery, fresh. */
    public static final int BATTERY_DECIVOLT = 90;

    private DumpSimulator() {}

    /**
     * @param lines     the session's lines, in order
     * @param position  NavMote ground position at session time t
     * @param sessionEnd when the NavMote stops recording
     */
    public static DumpResult run(
            List<NavLine> lines,
            int navmote,
            int session,
            DoubleFunction<Vec2> position,
            double sessionEnd,
            Deployment deployment,
            LossProfile profile,
            Rng rng) {
        List<AirPacket> air = new ArrayList<>();
        Map<Integer, List<StoredLine>> stores = new TreeMap<>();
        for (int id : deployment.netmotes()) {
            stores.put(id, new ArrayList<>());
        }
        List<List<Integer>> storedBy = new ArrayList<>();
        for (int i = 0; i < lines.size(); i++) {
            storedBy.add(new ArrayList<>());
        }
        int[] ackedBy = new int[lines.size()];
        Map<Integer, List<double[]>> heard = new HashMap<>();
        Map<Integer, List<Double>> dumpTimes = new HashMap<>();
        for (int id : deployment.netmotes()) {
            heard.put(id, new ArrayList<>());
            dumpTimes.put(id, new ArrayList<>());
        }
        byte[][] bytes = new byte[lines.size()][];
        for (int i = 0; i < lines.size(); i++) {
            bytes[i] = lines.get(i).line().encode();
        }
        double range = deployment.dumpRangeM();
        int next = 0;
        int current = -1;
        int misses = 0;
        double t = 0;
        double lastProgress = sessionEnd;
        while (next < lines.size() && t < Math.max(sessionEnd, lastProgress) + GIVE_UP_S) {
            if (lines.get(next).createdS() > t) {
                t = lines.get(next).createdS();
                continue;
            }
            Vec2 p = position.apply(Math.min(t, sessionEnd));
            if (current < 0) {
                int pending = 0;
                for (int i = next; i < lines.size() && lines.get(i).createdS() <= t; i++) {
                    pending++;
                }
                air.add(new AirPacket(
                        t,
                        navmote,
                        0xFFFF,
                        new Message.NavPing(navmote, session, Math.min(pending, 0xFFFF), BATTERY_DECIVOLT)));
                int best = -1;
                double bestQ = 0;
                double replyT = t + 0.005;
                for (int id : deployment.netmotes()) {
                    double q = Radio.quality(p.distance(deployment.position(id)), range);
                    if (q <= 0 || !rng.chance(q)) {
                        continue;
                    }
                    heard.get(id).add(new double[] {t, q});
                    if (!rng.chance(q)) {
                        continue; // the reply did not make it back
                    }
                    int free = Math.max(0, EEPROM_LINES - stores.get(id).size());
                    air.add(new AirPacket(
                            replyT, id, navmote, new Message.NavPingReply(id, free, Radio.qualityByte(q))));
                    replyT += 0.006;
                    if (free > 0 && q > bestQ) {
                        best = id;
                        bestQ = q;
                    }
                }
                if (best >= 0) {
                    current = best;
                    misses = 0;
                    t = replyT + 0.01;
                } else {
                    t += PING_INTERVAL_S;
                }
                continue;
            }
            NavLine line = lines.get(next);
            air.add(new AirPacket(
                    t, navmote, current, new Message.NavDump(navmote, session, line.lineSeq(), line.line())));
            double q = Radio.quality(p.distance(deployment.position(current)), range);
            boolean stored = rng.chance(q * (1 - profile.dumpLoss()));
            boolean acked = false;
            if (stored) {
                heard.get(current).add(new double[] {t, q});
                dumpTimes.get(current).add(t);
                stores.get(current).add(new StoredLine(line.index(), bytes[line.index()], t + 0.02));
                storedBy.get(line.index()).add(current);
                air.add(new AirPacket(
                        t + 0.02, current, navmote, new Message.NavDumpAck(current, navmote, session, line.lineSeq())));
                // The ack is short and sent right back, so it is lost less often than the line itself; the
                // profile's ackLoss holds at full link quality and triples at the edge of range.
                acked = !rng.chance(profile.ackLoss() * (1 + 2 * (1 - q)));
            }
            if (acked) {
                ackedBy[line.index()] = current;
                lastProgress = t;
                next++;
                misses = 0;
            } else if (++misses >= MAX_MISSES) {
                current = -1;
            }
            t += LINE_TIME_S;
        }
        return new DumpResult(air, stores, storedBy, ackedBy, heard, dumpTimes, t);
    }
}
