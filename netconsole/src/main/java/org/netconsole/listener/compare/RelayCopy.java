package org.netconsole.listener.compare;

/**
 * The copies of a line that reached the RelayMote from one NetMote with the same bytes; immutable.
 *
 * @param seq    unwrapped lineSeq (by the shared reassembly, see {@link RelayUnwrapper})
 * @param origin the NetMote whose EEPROM held it
 * @param hops   hops the first of them travelled
 * @param bytes  the 16 line bytes as received
 * @param offset stream offset of the first one's frame in the relay input
 * @param copies how many such copies arrived (at least 1)
 */
public record RelayCopy(long seq, int origin, int hops, byte[] bytes, long offset, int copies) {
    public RelayCopy {
        bytes = bytes.clone();
        if (copies < 1) {
            throw new IllegalArgumentException("copies " + copies);
        }
    }

    public RelayCopy(long seq, int origin, int hops, byte[] bytes, long offset) {
        this(seq, origin, hops, bytes, offset, 1);
    }

    @Override
    public byte[] bytes() {
        return bytes.clone();
    }

    boolean sameBytes(byte[] other) {
        return java.util.Arrays.equals(bytes, other);
    }
}
