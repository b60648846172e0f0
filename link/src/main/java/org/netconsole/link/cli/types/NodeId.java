package org.netconsole.link.cli.types;

/**
 * "ID|all" (listener control --node): a NetMote SerialID 0..9999 (id = 100*col + row, 0 the RelayMote),
 * decimal or 0x hexadecimal, or all NetMotes (the broadcast address 0xFFFF).
 */
public record NodeId(int address) {
    public static final int BROADCAST = 0xFFFF;
    public static final int MAX_SERIAL_ID = 9999;
    public static final NodeId ALL = new NodeId(BROADCAST);

    public NodeId {
        if ((address < 0 || address > MAX_SERIAL_ID) && address != BROADCAST) {
            throw new IllegalArgumentException("node " + address + " is not a NetMote SerialID (0..9999) or all");
        }
    }

    public boolean all() {
        return address == BROADCAST;
    }

    public static NodeId parse(String text) {
        String t = text.strip();
        if (t.equalsIgnoreCase("all")) {
            return ALL;
        }
        long id;
        try {
            id = Numbers.hexOrDecimal(t);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("'" + t + "' is not a NetMote SerialID (such as 101) or 'all'");
        }
        if (id < 0 || id > MAX_SERIAL_ID) {
            throw new IllegalArgumentException(t + " is not a NetMote SerialID (0..9999, id = 100*col + row) or 'all'");
        }
        return new NodeId((int) id);
    }

    @Override
    public String toString() {
        return all() ? "all" : Integer.toString(address);
    }

    public static final class Converter extends ParsingConverter<NodeId> {
        @Override
        protected NodeId parse(String text) {
            return NodeId.parse(text);
        }
    }
}
