package org.netconsole.listener.control;

import org.netconsole.core.msg.Message;

/**
 * A CONTROL command to send (PROTOCOL.md section 4); immutable.
 *
 * @param target SerialID of a NetMote, a NavMote address (NAV_RESET) or 0xFFFF for all
 * @param command {@link Message.Control#RESTART} and friends
 * @param arg     PA_POW for SET_RF_POWER, seconds for TELEMETRY_INTERVAL, else 0
 * @param xDm     NAV_RESET start position, decimetres east of the deployment origin
 * @param yDm     NAV_RESET start position, decimetres north
 */
public record ControlRequest(int target, int command, int arg, int xDm, int yDm) {
    public static final int BROADCAST = 0xFFFF;

    public ControlRequest {
        if (target < 0 || target > 0xFFFF) {
            throw new IllegalArgumentException("target " + target + " is not a 16-bit address");
        }
        if (arg < 0 || arg > 0xFF) {
            throw new IllegalArgumentException("argument " + arg + " does not fit one byte");
        }
        if (xDm < Short.MIN_VALUE || xDm > Short.MAX_VALUE || yDm < Short.MIN_VALUE || yDm > Short.MAX_VALUE) {
            throw new IllegalArgumentException("start position outside +-3276.7 m");
        }
    }

    public static ControlRequest restart(int target) {
        return new ControlRequest(target, Message.Control.RESTART, 0, 0, 0);
    }

    public static ControlRequest rfPower(int target, int paPow) {
        if (paPow < 1 || paPow > 0xFF) {
            throw new IllegalArgumentException("PA_POW must be 0x01..0xFF (PROTOCOL.md), not " + paPow);
        }
        return new ControlRequest(target, Message.Control.SET_RF_POWER, paPow, 0, 0);
    }

    public static ControlRequest telemetryInterval(int target, int seconds) {
        if (seconds < 1 || seconds > 255) {
            throw new IllegalArgumentException("telemetry interval must be 1..255 s, not " + seconds);
        }
        return new ControlRequest(target, Message.Control.TELEMETRY_INTERVAL, seconds, 0, 0);
    }

    public static ControlRequest navReset(int navmote, int xDm, int yDm) {
        if ((navmote & 0x8000) == 0 && navmote != BROADCAST) {
            throw new IllegalArgumentException(
                    String.format("NAV_RESET targets a NavMote (0x8000..0x80FF), not %d", navmote));
        }
        return new ControlRequest(navmote, Message.Control.NAV_RESET, 0, xDm, yDm);
    }

    public boolean isBroadcast() {
        return target == BROADCAST;
    }

    public Message.Control toMessage(int seq) {
        return new Message.Control(target, command, arg, seq, xDm, yDm);
    }

    public String describe() {
        String what = switch (command) {
            case Message.Control.RESTART -> "RESTART";
            case Message.Control.SET_RF_POWER -> "SET_RF_POWER " + PaPower.describe(arg);
            case Message.Control.NAV_RESET -> String.format("NAV_RESET start (%.1f m, %.1f m)", xDm / 10.0, yDm / 10.0);
            case Message.Control.TELEMETRY_INTERVAL -> "TELEMETRY_INTERVAL " + arg + " s";
            default -> String.format("command 0x%02X", command);
        };
        return what + " to " + (isBroadcast() ? "all (0xFFFF)" : org.netconsole.link.dump.PacketSummaries.id(target));
    }
}
