package org.netconsole.sim.network;

import org.netconsole.core.msg.Message;

/** A packet sent over the radio at session time {@code t} (s) from {@code src} to {@code dest}. */
public record AirPacket(double t, int src, int dest, Message message) {}
