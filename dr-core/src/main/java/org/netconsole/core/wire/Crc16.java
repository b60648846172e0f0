package org.netconsole.core.wire;

/** CRC-16/XMODEM (poly 0x1021, init 0, no reflection, no final XOR), as the TinyOS UART framing uses. */
public final class Crc16 {
    private static final char[] TABLE = new char[256];

    static {
        for (int i = 0; i < 256; i++) {
            int crc = i << 8;
            for (int b = 0; b < 8; b++) {
                crc = (crc & 0x8000) != 0 ? (crc << 1) ^ 0x1021 : crc << 1;
            }
            TABLE[i] = (char) (crc & 0xFFFF);
        }
    }

    private Crc16() {
    }

    /** CRC of {@code len} bytes of {@code data} from {@code off}. */
    public static int of(byte[] data, int off, int len) {
        int crc = 0;
        for (int i = off, end = off + len; i < end; i++) {
            crc = (crc << 8) ^ TABLE[((crc >>> 8) ^ data[i]) & 0xFF];
        }
        return crc & 0xFFFF;
    }

    public static int of(byte[] data) {
        return of(data, 0, data.length);
    }
}
