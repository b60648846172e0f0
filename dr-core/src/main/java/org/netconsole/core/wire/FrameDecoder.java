package org.netconsole.core.wire;

/**
 * Streaming decoder for the TinyOS HDLC-like serial framing, both dialects on one stream.
 * Feed it arbitrary chunks; a frame may span chunks. Every flag byte closes the frame in
 * progress and opens the next, so noise, truncation and oversize frames cost at most the
 * frame they hit. Not thread-safe: one decoder per byte stream, fed from one thread.
 *
 * <p>One sequence is read two ways: {@code 7D 7E}. PROTOCOL.md lets an encoder escape any
 * byte, and an encoder that escapes 0x5E puts exactly that on the wire; a frame cut right after
 * an escape byte does too, just before the next frame's opening flag. The decoder first reads it
 * as an escaped 0x5E; if the frame then fails its CRC, it reads the 0x7E as a flag instead: the
 * part before it is a broken frame and a new frame starts there. The CRC decides, so neither
 * reading can let a corrupted frame through, and neither kind of capture loses a good frame.
 */
public final class FrameDecoder {
    /** Largest frame, in unescaped bytes between the flags, that is kept (PROTOCOL.md section 2). */
    public static final int MAX_FRAME = 256;
    static final int FLAG = 0x7E;
    static final int ESCAPE = 0x7D;
    private static final int MIN_FRAME = 4;
    /** Pending {@code 7D 7E} readings per frame; past this a {@code 7D 7E} is a flag at once. */
    private static final int MAX_AMBIGUOUS = 8;

    private final FrameListener listener;
    private final byte[] buf = new byte[MAX_FRAME];
    private int len;
    private boolean inFrame;
    private boolean escape;
    private boolean overflow;
    private long frameStart;
    private long position;
    // Where each 7D 7E read as 0x5E sits in buf, and the stream offset of its 7E.
    private final int[] ambiguousAt = new int[MAX_AMBIGUOUS];
    private final long[] ambiguousOffset = new long[MAX_AMBIGUOUS];
    private int ambiguous;

    private long frames;
    private long packets;
    private long crcErrors;
    private long oversize;
    private long unknownProtocol;
    private long malformed;
    private long shortFrames;
    private long noiseBytes;

    public FrameDecoder(FrameListener listener) {
        this.listener = listener;
    }

    public void feed(byte[] data) {
        feed(data, 0, data.length, 0L);
    }

    /**
     * Decodes {@code n} bytes from {@code off}; frames completed by them go to the listener,
     * stamped with {@code timeMicros} (the time the source read these bytes).
     */
    public void feed(byte[] data, int off, int n, long timeMicros) {
        // Locals keep the hot loop in registers; fields are written back at the end.
        int len = this.len;
        boolean inFrame = this.inFrame;
        boolean escape = this.escape;
        boolean overflow = this.overflow;
        long base = position - off;
        final byte[] buf = this.buf;
        for (int i = off, end = off + n; i < end; i++) {
            if (inFrame && !escape && !overflow) {
                // Fast path: plain frame bytes go straight to the buffer until a flag or an escape.
                int room = MAX_FRAME - len;
                int stop = end - i < room ? end : i + room;
                while (i < stop) {
                    byte x = data[i];
                    if (x == (byte) FLAG || x == (byte) ESCAPE) {
                        break;
                    }
                    buf[len++] = x;
                    i++;
                }
                if (i == end) {
                    break;
                }
            }
            int b = data[i] & 0xFF;
            if (b == FLAG) {
                if (escape && !overflow && ambiguous < MAX_AMBIGUOUS && (len < MAX_FRAME || ambiguous > 0)) {
                    // 7D 7E: an escaped 0x5E for now; finishFrame may read it as a flag after all.
                    escape = false;
                    if (len == MAX_FRAME) {
                        this.len = len;
                        splitAtFirstAmbiguity();
                        len = this.len;
                    }
                    ambiguousAt[ambiguous] = len;
                    ambiguousOffset[ambiguous++] = base + i;
                    buf[len++] = (byte) 0x5E;
                    continue;
                }
                if (inFrame) {
                    this.len = len;
                    this.escape = escape;
                    this.overflow = overflow;
                    finishFrame(timeMicros);
                }
                inFrame = true;
                frameStart = base + i;
                len = 0;
                escape = false;
                overflow = false;
                ambiguous = 0;
            } else if (!inFrame) {
                noiseBytes++;
            } else if (overflow) {
                // discard until the next flag
            } else if (b == ESCAPE && !escape) {
                escape = true;
            } else {
                if (escape) {
                    b ^= 0x20;
                    escape = false;
                }
                if (len == MAX_FRAME && ambiguous > 0) {
                    // Too long as one frame: it was two, split where the 7E was a flag.
                    this.len = len;
                    splitAtFirstAmbiguity();
                    len = this.len;
                }
                if (len == MAX_FRAME) {
                    overflow = true;
                } else {
                    buf[len++] = (byte) b;
                }
            }
        }
        this.len = len;
        this.inFrame = inFrame;
        this.escape = escape;
        this.overflow = overflow;
        position += n;
    }

    private void finishFrame(long timeMicros) {
        while (true) {
            if (overflow) {
                oversize++;
                listener.onRejected(frameStart, FrameListener.Rejection.OVERSIZE);
                return;
            }
            if (len == 0) {
                return; // back-to-back flags
            }
            boolean crcOk = !escape && len >= MIN_FRAME
                    && Crc16.of(buf, 0, len - 2) == ((buf[len - 2] & 0xFF) | (buf[len - 1] & 0xFF) << 8);
            if (crcOk) {
                break;
            }
            if (ambiguous > 0) {
                splitAtFirstAmbiguity(); // read the first 7D 7E as "broken frame, flag" and try the rest
                continue;
            }
            if (len < MIN_FRAME) {
                shortFrames++;
            } else {
                crcErrors++;
                listener.onRejected(frameStart, FrameListener.Rejection.CRC);
            }
            return;
        }
        int end = len - 2;
        int proto = buf[0] & 0xFF;
        Frame frame = switch (proto) {
            case 0x42 -> packetFrame(Dialect.TINYOS1, Frame.Kind.PACKET, -1, 1, end, timeMicros);
            case 0x41 -> end < 2 ? null
                    : packetFrame(Dialect.TINYOS1, Frame.Kind.PACKET_ACK, buf[1] & 0xFF, 2, end, timeMicros);
            case 0x40 -> ackFrame(Dialect.TINYOS1, end, timeMicros);
            case 0x45 -> packetFrame(Dialect.TINYOS2, Frame.Kind.PACKET, -1, 1, end, timeMicros);
            case 0x44 -> end < 2 ? null
                    : packetFrame(Dialect.TINYOS2, Frame.Kind.PACKET_ACK, buf[1] & 0xFF, 2, end, timeMicros);
            case 0x43 -> ackFrame(Dialect.TINYOS2, end, timeMicros);
            default -> {
                unknownProtocol++;
                listener.onRejected(frameStart, FrameListener.Rejection.UNKNOWN_PROTOCOL);
                yield null;
            }
        };
        if (frame != null) {
            frames++;
            if (frame.hasPacket()) {
                packets++;
            }
            listener.onFrame(frame);
        }
    }

    /**
     * Takes the first pending {@code 7D 7E} as an escape cut short by a flag: the bytes before it
     * are a broken frame (counted), and the frame in progress restarts at that flag.
     */
    private void splitAtFirstAmbiguity() {
        int at = ambiguousAt[0];
        if (at >= MIN_FRAME) {
            crcErrors++;
            listener.onRejected(frameStart, FrameListener.Rejection.CRC);
        } else if (at > 0) {
            shortFrames++;
        }
        int keep = len - at - 1;
        System.arraycopy(buf, at + 1, buf, 0, keep);
        len = keep;
        frameStart = ambiguousOffset[0];
        for (int k = 1; k < ambiguous; k++) {
            ambiguousAt[k - 1] = ambiguousAt[k] - at - 1;
            ambiguousOffset[k - 1] = ambiguousOffset[k];
        }
        ambiguous--;
    }

    private Frame ackFrame(Dialect dialect, int end, long timeMicros) {
        if (end != 2) {
            return malformed();
        }
        return new Frame(frameStart, timeMicros, Frame.Kind.ACK, dialect, buf[1] & 0xFF, null);
    }

    private Frame packetFrame(Dialect dialect, Frame.Kind kind, int token, int p, int end, long timeMicros) {
        Packet packet;
        if (dialect == Dialect.TINYOS1) {
            if (end - p < 5) {
                return malformed();
            }
            int length = buf[p + 4] & 0xFF;
            if (length != end - p - 5 || length > Dialect.TINYOS1_MAX_PAYLOAD) {
                return malformed();
            }
            packet = new Packet(dialect, buf[p + 2] & 0xFF, (buf[p] & 0xFF) | (buf[p + 1] & 0xFF) << 8,
                    Packet.NO_SRC, buf[p + 3] & 0xFF, java.util.Arrays.copyOfRange(buf, p + 5, end));
        } else {
            if (end - p < 8) {
                return malformed();
            }
            if (buf[p] != 0x00) {
                unknownProtocol++; // a dispatch other than AM: not ours to read
                listener.onRejected(frameStart, FrameListener.Rejection.UNKNOWN_PROTOCOL);
                return null;
            }
            int length = buf[p + 5] & 0xFF;
            if (length != end - p - 8) {
                return malformed();
            }
            packet = new Packet(dialect, buf[p + 7] & 0xFF, (buf[p + 1] & 0xFF) << 8 | (buf[p + 2] & 0xFF),
                    (buf[p + 3] & 0xFF) << 8 | (buf[p + 4] & 0xFF), buf[p + 6] & 0xFF,
                    java.util.Arrays.copyOfRange(buf, p + 8, end));
        }
        return new Frame(frameStart, timeMicros, kind, dialect, token, packet);
    }

    private Frame malformed() {
        malformed++;
        listener.onRejected(frameStart, FrameListener.Rejection.MALFORMED);
        return null;
    }

    /** Bytes fed so far: the stream offset of the next byte. */
    public long position() {
        return position;
    }

    public DecoderCounters counters() {
        return new DecoderCounters(position, frames, packets, crcErrors, oversize, unknownProtocol, malformed,
                shortFrames, noiseBytes);
    }
}
