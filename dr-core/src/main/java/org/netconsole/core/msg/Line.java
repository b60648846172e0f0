package org.netconsole.core.msg;

import java.util.HexFormat;

/**
 * The 16-byte NavMote line (PROTOCOL.md section 5), the unit of trajectory data.
 * Decoding is strict, so {@link #encode()} gives back exactly the bytes a line was decoded from.
 */
public sealed interface Line permits Line.Header, Line.Sample, Line.Event {
    int SIZE = 16;
    int MAX_TICK = 0xFFFFFF;

    /** Sample index since the session started, at the session's sample rate. */
    int tick();

    /** The kind byte: 'H', 'M', 'm', 'R' or 'E'. */
    char kind();

    byte[] encode();

    /** Kinds of {@link Sample} line. */
    enum SampleKind {
        /** 'M': maximum of the 8-sample moving average of az, channels are 8-sample means. */
        MAX('M'),
        /** 'm': minimum of the moving average. */
        MIN('m'),
        /** 'R': one raw, unaveraged sample (raw mode). */
        RAW('R');

        private final char code;

        SampleKind(char code) {
            this.code = code;
        }

        public char code() {
            return code;
        }
    }

    /** Session header, lineSeq 0. */
    record Header(int tick, int navmote, int rateCentiHz, int startXDm, int startYDm, long sessionStartGlobalMs)
            implements Line {
        public Header {
            Bytes.check("tick", tick, 0, MAX_TICK);
            Bytes.check("navmote", navmote, 0, 0xFFFF);
            Bytes.check("rateCentiHz", rateCentiHz, 1, 0xFFFF);
            Bytes.check("startXDm", startXDm, Short.MIN_VALUE, Short.MAX_VALUE);
            Bytes.check("startYDm", startYDm, Short.MIN_VALUE, Short.MAX_VALUE);
            Bytes.check("sessionStartGlobalMs", sessionStartGlobalMs, 0, 0xFFFFFFFFL);
        }

        @Override
        public char kind() {
            return 'H';
        }

        /** Samples per second. */
        public double sampleRateHz() {
            return rateCentiHz / 100.0;
        }

        @Override
        public byte[] encode() {
            byte[] b = start('H', tick);
            Bytes.put16(b, 4, navmote);
            Bytes.put16(b, 6, rateCentiHz);
            Bytes.put16(b, 8, startXDm);
            Bytes.put16(b, 10, startYDm);
            Bytes.put32(b, 12, sessionStartGlobalMs);
            return b;
        }
    }

    /**
     * An extremum ('M', 'm') or raw ('R') sample: accelerations in milli-g (gravity-positive,
     * body axes X forward, Y right, Z down), magnetic field in units of 10 nT.
     */
    record Sample(SampleKind sampleKind, int tick, int ax, int ay, int az, int mx, int my, int mz) implements Line {
        public Sample {
            if (sampleKind == null) {
                throw new IllegalArgumentException("sample kind is required");
            }
            Bytes.check("tick", tick, 0, MAX_TICK);
            // One test, no array: this runs for every line decoded, before the JIT has optimised it.
            if ((short) ax != ax || (short) ay != ay || (short) az != az || (short) mx != mx || (short) my != my
                    || (short) mz != mz) {
                for (int v : new int[] {ax, ay, az, mx, my, mz}) {
                    Bytes.check("channel", v, Short.MIN_VALUE, Short.MAX_VALUE);
                }
            }
        }

        @Override
        public char kind() {
            return sampleKind.code();
        }

        public boolean isExtremum() {
            return sampleKind != SampleKind.RAW;
        }

        /**
         * Whether az (for a raw sample every accelerometer axis, {@link SensorRange#rawReading}) is a value
         * the sensor can report ({@link SensorRange#stepReading}); else the line was corrupted after the
         * NavMote wrote it, and step detection and gap compensation take it as lost.
         */
        public boolean readable() {
            return sampleKind == SampleKind.RAW ? SensorRange.rawReading(ax, ay, az) : SensorRange.stepReading(az);
        }

        @Override
        public byte[] encode() {
            byte[] b = start(sampleKind.code(), tick);
            Bytes.put16(b, 4, ax);
            Bytes.put16(b, 6, ay);
            Bytes.put16(b, 8, az);
            Bytes.put16(b, 10, mx);
            Bytes.put16(b, 12, my);
            Bytes.put16(b, 14, mz);
            return b;
        }
    }

    /** An event: 1 calibration walk starts, 2 calibration walk ends, 3 operator mark. */
    record Event(int tick, int code) implements Line {
        public static final int CALIBRATION_START = 1;
        public static final int CALIBRATION_END = 2;
        public static final int OPERATOR_MARK = 3;

        public Event {
            Bytes.check("tick", tick, 0, MAX_TICK);
            Bytes.check("event code", code, CALIBRATION_START, OPERATOR_MARK);
        }

        @Override
        public char kind() {
            return 'E';
        }

        @Override
        public byte[] encode() {
            byte[] b = start('E', tick);
            b[4] = (byte) code;
            return b;
        }
    }

    private static byte[] start(char kind, int tick) {
        byte[] b = new byte[SIZE];
        b[0] = (byte) kind;
        Bytes.put24(b, 1, tick);
        return b;
    }

    /** Decodes 16 bytes at {@code off}; throws {@link MalformedException} with the reason. */
    static Line decode(byte[] b, int off) {
        if (b.length - off < SIZE) {
            throw new MalformedException("line needs 16 bytes, got " + (b.length - off));
        }
        // Fields are read in place: no copy per line on the decode path.
        int tick = Bytes.u24(b, off + 1);
        char kind = (char) (b[off] & 0xFF);
        try {
            return switch (kind) {
                case 'H' -> new Header(tick, Bytes.u16(b, off + 4), Bytes.u16(b, off + 6), Bytes.i16(b, off + 8),
                        Bytes.i16(b, off + 10), Bytes.u32(b, off + 12));
                case 'M', 'm', 'R' -> new Sample(kind == 'M' ? SampleKind.MAX : kind == 'm' ? SampleKind.MIN
                        : SampleKind.RAW, tick, Bytes.i16(b, off + 4), Bytes.i16(b, off + 6), Bytes.i16(b, off + 8),
                        Bytes.i16(b, off + 10), Bytes.i16(b, off + 12), Bytes.i16(b, off + 14));
                case 'E' -> {
                    for (int i = 5; i < SIZE; i++) {
                        if (b[off + i] != 0) {
                            throw new MalformedException("event line has non-zero padding");
                        }
                    }
                    yield new Event(tick, b[off + 4] & 0xFF);
                }
                default -> throw new MalformedException("unknown line kind 0x" + HexFormat.of().toHexDigits((byte) kind));
            };
        } catch (IllegalArgumentException e) {
            throw new MalformedException("bad line: " + e.getMessage());
        }
    }

    /** Decodes one 16-byte line. */
    static Line decode(byte[] line16) {
        if (line16.length != SIZE) {
            throw new MalformedException("line needs 16 bytes, got " + line16.length);
        }
        return decode(line16, 0);
    }
}
