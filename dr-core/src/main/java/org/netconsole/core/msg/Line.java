package org.netconsole.core.msg;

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

    /** {@link #encode()} into {@code b[0..16)}. */
    default void encodeInto(byte[] b) {
        System.arraycopy(encode(), 0, b, 0, SIZE);
    }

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

        LineLayout layout() {
            return this == MAX ? LineLayout.MAX : this == MIN ? LineLayout.MIN : LineLayout.RAW;
        }
    }

    /** Session header, lineSeq 0. */
    record Header(int tick, int navmote, int rateCentiHz, int startXDm, int startYDm, long sessionStartGlobalMs)
            implements Line {
        public Header {
            LineLayout.TICK.check(tick);
            LineLayout.HEADER.fields().checkAll(navmote, rateCentiHz, startXDm, startYDm, sessionStartGlobalMs);
        }

        @Override
        public char kind() {
            return 'H';
        }

        /** Samples per second. */
        public double sampleRateHz() {
            return rateCentiHz / 100.0;
        }

        /**
         * Whether {@link #sampleRateHz()} is one the firmware's rule can walk at: the 8-sample mean's first null
         * (rate / 8) above walking's 3 Hz (paper III-B), so at least 24 Hz, and at most twice the DMC-SX's 30 Hz that
         * step detection's periods are set at. A NetMote's EEPROM fault re-framed with a good CRC can flip the rate's
         * high byte (3000 -> 28856 or 30136 centi-Hz: every time a tenth, the walk read as a 2.7 s burst).
         */
        public boolean plausibleRate() {
            double hz = sampleRateHz();
            return hz >= 24 && hz <= 60;
        }

        @Override
        public byte[] encode() {
            return LineLayout.HEADER.encode(tick, navmote, rateCentiHz, startXDm, startYDm, sessionStartGlobalMs);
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
            LineLayout.TICK.check(tick);
            // One test, no array: this runs for every line decoded, before the JIT has optimised it.
            if ((short) ax != ax
                    || (short) ay != ay
                    || (short) az != az
                    || (short) mx != mx
                    || (short) my != my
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
            return readable(sampleKind == SampleKind.RAW, ax, ay, az);
        }

        /** {@link #readable()} of a raw ({@code raw}) or extremum sample with these accelerations. */
        public static boolean readable(boolean raw, int ax, int ay, int az) {
            return raw ? SensorRange.rawReading(ax, ay, az) : SensorRange.stepReading(az);
        }

        @Override
        public byte[] encode() {
            return sampleKind.layout().encode(tick, ax, ay, az, mx, my, mz);
        }

        /** As {@link #encode()}, without an array per line (the reassembler packs each line it receives). */
        @Override
        public void encodeInto(byte[] b) {
            LineLayout l = sampleKind.layout();
            b[0] = (byte) l.kind();
            LineLayout.TICK.write(b, 0, tick);
            Fields f = l.fields();
            f.get(0).write(b, 0, ax);
            f.get(1).write(b, 0, ay);
            f.get(2).write(b, 0, az);
            f.get(3).write(b, 0, mx);
            f.get(4).write(b, 0, my);
            f.get(5).write(b, 0, mz);
        }
    }

    /** An event: 1 calibration walk starts, 2 calibration walk ends, 3 operator mark. */
    record Event(int tick, int code) implements Line {
        public static final int CALIBRATION_START = 1;
        public static final int CALIBRATION_END = 2;
        public static final int OPERATOR_MARK = 3;

        public Event {
            LineLayout.TICK.check(tick);
            LineLayout.EVENT.fields().check(0, code);
        }

        @Override
        public char kind() {
            return 'E';
        }

        @Override
        public byte[] encode() {
            return LineLayout.EVENT.encode(tick, code);
        }
    }

    /** Decodes 16 bytes at {@code off}; throws {@link MalformedException} with the reason. */
    static Line decode(byte[] b, int off) {
        if (b.length - off < SIZE) {
            throw new MalformedException("line needs 16 bytes, got " + (b.length - off));
        }
        String why = LineLayout.problem(b, off);
        if (why != null) {
            throw new MalformedException("bad line: " + why);
        }
        return decodeValid(b, off);
    }

    /** Decodes 16 bytes at {@code off} that {@link LineLayout#problem} found nothing wrong with. */
    static Line decodeValid(byte[] b, int off) {
        // Fields are read in place: no copy per line on the decode path.
        int tick = LineLayout.TICK.readInt(b, off);
        LineLayout l = LineLayout.of(b[off]);
        return switch (l) {
            case HEADER ->
                new Header(
                        tick,
                        l.fields().read(0, b, off),
                        l.fields().read(1, b, off),
                        l.fields().read(2, b, off),
                        l.fields().read(3, b, off),
                        l.fields().get(4).read(b, off));
            case MAX, MIN, RAW ->
                new Sample(
                        l == LineLayout.MAX ? SampleKind.MAX : l == LineLayout.MIN ? SampleKind.MIN : SampleKind.RAW,
                        tick,
                        l.fields().read(0, b, off),
                        l.fields().read(1, b, off),
                        l.fields().read(2, b, off),
                        l.fields().read(3, b, off),
                        l.fields().read(4, b, off),
                        l.fields().read(5, b, off));
            case EVENT -> new Event(tick, l.fields().read(0, b, off));
        };
    }

    /** Decodes one 16-byte line. */
    static Line decode(byte[] line16) {
        if (line16.length != SIZE) {
            throw new MalformedException("line needs 16 bytes, got " + line16.length);
        }
        return decode(line16, 0);
    }
}
