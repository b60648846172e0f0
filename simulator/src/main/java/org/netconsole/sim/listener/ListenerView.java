package org.netconsole.sim.listener;

import java.util.ArrayList;
import java.util.List;
import org.netconsole.core.wire.Dialect;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.Rng;
import org.netconsole.sim.network.AirPacket;
import org.netconsole.sim.network.UartWriter;
import org.netconsole.sim.output.CaptureTimeline;

/**
 * The Listener (paper section III-B.2): a base station that eavesdrops on the dump traffic
 * (NAV_PING, NAV_PING_REPLY, NAV_DUMP, NAV_DUMP_ACK) without taking part, and forwards what it hears
 * to its UART. It hears the NavMote's lines as they were sent, before any EEPROM fault, so its
 * capture can be compared with the RelayMote's. It misses a fraction of the packets.
 */
public final class ListenerView {
    /** The capture, how many air packets it carries intact, and when its frames were sent. */
    public record Capture(byte[] bytes, int heard, int sent, CaptureTimeline timeline) {}

    private ListenerView() {}

    public static Capture capture(List<AirPacket> air, Dialect dialect, int group, LossProfile profile, Rng rng) {
        List<UartWriter.Outgoing> heard = new ArrayList<>();
        for (AirPacket p : air) {
            if (!rng.chance(profile.listenerLoss())) {
                heard.add(UartWriter.Outgoing.of(p.t(), p.src(), p.dest(), p.message()));
            }
        }
        UartWriter.Result r = UartWriter.write(
                heard,
                dialect,
                group,
                profile.uartCorruptFrames(),
                profile.uartNoisePerMinute(),
                profile.truncatedEnds(),
                rng);
        int ok = 0;
        for (boolean d : r.delivered()) {
            if (d) {
                ok++;
            }
        }
        double[] times = new double[heard.size()];
        for (int i = 0; i < times.length; i++) {
            times[i] = heard.get(i).t();
        }
        return new Capture(r.bytes(), ok, air.size(), new CaptureTimeline(times, r.offsets(), r.bytes().length));
    }
}
