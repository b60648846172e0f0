package org.netconsole.listener.compare;

/**
 * One EXFIL copy of a line as it reached the RelayMote; immutable.
 *
 * @param seq    unwrapped lineSeq (by the shared reassembly, see {@link RelayUnwrapper})
 * @param origin the NetMote whose EEPROM held it
 * @param hops   hops it travelled
 * @param bytes  the 16 line bytes as received
 * @param offset stream offset of its frame in the relay input
 */
public record RelayCopy(long seq, int origin, int hops, byte[] bytes, long offset) {
    public RelayCopy {
        bytes = bytes.clone();
    }

    @Override
    public byte[] bytes() {
        return bytes.clone();
    }

    boolean sameBytes(byte[] other) {
        return java.util.Arrays.equals(bytes, other);
    }
}
