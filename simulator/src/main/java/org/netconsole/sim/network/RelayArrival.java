package org.netconsole.sim.network;

import org.netconsole.core.msg.Message;

/**
 * A packet reaching the RelayMote at session time {@code t}, from the NetMote {@code lastHop}.
 * {@code lineIndex} is the session line an EXFIL carries (-1 for telemetry).
 */
public record RelayArrival(double t, int lastHop, Message message, int lineIndex) {}
