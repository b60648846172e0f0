package org.netconsole.core.wire;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.nio.ByteOrder;
import java.util.Arrays;
import java.util.HexFormat;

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

    private static final VarHandle LONGS = MethodHandles.byteArrayViewVarHandle(long[].class, ByteOrder.LITTLE_ENDIAN);
    private static final long HIGHS = 0x8080808080808080L;
    private static final long SPECIAL_BITS = 0x7C7C7C7C7C7C7C7CL;
    private static final long SPECIAL_HIGH = 0xFBFBFBFBFBFBFBFBL;

    private final FrameListener listener;
    private final byte[] buf = new byte[MAX_FRAME];
    private final PacketView view = new PacketView();
    private int len;
    private boolean inFrame;
    private boolean escape;
    private boolean overflow;
    private long frameStart;
    private long position;
    private long startPosition;
    // Where each 7D 7E read as 0x5E sits in buf, and the stream offset of its 7E.
    private final int[] ambiguousAt = new int[MAX_AMBIGUOUS];
    private final long[] ambiguousOffset = new long[MAX_AMBIGUOUS];
    private int ambiguous;
    private int unstuffed;
    // The chunk being fed: its stream offset minus its array offset, and its time.
    private long chunkBase;
    private long chunkTime;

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

    /**
     * A decoder that has just read a flag at stream offset {@code flagOffset}, for decoding a
     * capture in blocks that each start at such a flag ({@link #lastBlockStart}); feed it the bytes
     * after the flag. Its counters count only what it was fed.
     */
    public FrameDecoder(FrameListener listener, long flagOffset) {
        this(listener);
        inFrame = true;
        frameStart = flagOffset;
        position = flagOffset + 1;
        startPosition = position;
    }

    /**
     * The last index in {@code data[from, to)} holding a flag that does not follow an escape byte,
     * or -1. Whatever came before, a decoder is in the same state after such a flag (it closed
     * the frame before and opened a new one), so a capture may be cut there: the bytes up to and
     * including the flag to one decoder, the flag and what follows to a {@link #FrameDecoder(FrameListener, long)}.
     */
    public static int lastBlockStart(byte[] data, int from, int to) {
        for (int k = to - 1; k >= Math.max(from, 1); k--) {
            if (data[k] == (byte) FLAG && data[k - 1] != (byte) ESCAPE) {
                return k;
            }
        }
        return -1;
    }

    public void feed(byte[] data) {
        feed(data, 0, data.length, 0L);
    }

    /**
     * Decodes {@code n} bytes from {@code off}; frames completed by them go to the listener,
     * stamped with {@code timeMicros} (the time the source read these bytes).
     */
    public void feed(byte[] data, int off, int n, long timeMicros) {
        long base = position - off;
        chunkBase = base;
        chunkTime = timeMicros;
        final int end = off + n;
        int i = off;
        while (i < end) {
            if (inFrame && !escape && !overflow) {
                if (len == 0 && ambiguous == 0) {
                    i = wholeFrames(data, i, end);
                    if (i == end) {
                        break;
                    }
                }
                int len = this.len;
                int room = MAX_FRAME - len;
                int copyEnd = end - i <= room ? end : i + room;
                int k = nextSpecial(data, i, copyEnd);
                System.arraycopy(data, i, buf, len, k - i);
                this.len = len + k - i;
                i = k;
                if (i == end) {
                    break;
                }
            }
            oneByte(data[i] & 0xFF, base + i, timeMicros);
            i++;
        }
        position += n;
    }

    /**
     * The common case, whole frames in this chunk from {@code data[i]} (just after a flag): each unescaped in one
     * pass and delivered. Returns where the first frame it cannot take so starts (the state machine's), or {@code
     * end}. Apart from {@link #feed} and with the chunk's base and time in fields, so that its loops hold few values.
     */
    private int wholeFrames(byte[] data, int i, int end) {
        // The loop runs once per chunk, so it stays interpreted until an OSR compile (tens of thousands of frames
        // into the run); its body, a method called once per frame, is compiled after a few hundred.
        for (int next; (next = wholeFrame(data, i, end)) >= 0; i = next) {
            if (next == end) {
                return end;
            }
        }
        return i;
    }

    /**
     * One whole frame from {@code data[i]} (just after a flag) unescaped and delivered: returns the index just past
     * the flag that opens the next frame, or -1 when the state machine must take this one ({@link #unstuff}).
     */
    private int wholeFrame(byte[] data, int i, int end) {
        int k = unstuff(data, i, end);
        if (k < 0) {
            return -1;
        }
        if (unstuffed > 0) {
            deliver(buf, 0, unstuffed, chunkTime);
        }
        // Back-to-back flags: the empty frames between them are nothing. One test, no rare exit of its own: the
        // chunk ending right after a flag (once a chunk) sets the mask, and a branch first taken after C2 compiled
        // this would be a trap and a recompile (measured: one a run with the two tests).
        while (((data[Math.min(k + 1, end - 1)] ^ (byte) FLAG) | ((end - 2 - k) >> 31)) == 0) {
            k++;
        }
        frameStart = chunkBase + k; // the last flag opens the next frame
        return k + 1;
    }

    // The byte-at-a-time state machine: flags, escapes, noise, overflow (kept out of feed's loop so
    // that loop stays small enough to be compiled early).
    private void oneByte(int b, long at, long timeMicros) {
        if (b == FLAG) {
            if (escape && !overflow && ambiguous < MAX_AMBIGUOUS && (len < MAX_FRAME || ambiguous > 0)) {
                // 7D 7E: an escaped 0x5E for now; finishFrame may read it as a flag after all.
                escape = false;
                if (len == MAX_FRAME) {
                    splitAtFirstAmbiguity();
                }
                ambiguousAt[ambiguous] = len;
                ambiguousOffset[ambiguous++] = at;
                buf[len++] = (byte) 0x5E;
                return;
            }
            if (inFrame) {
                finishFrame(timeMicros);
            }
            inFrame = true;
            frameStart = at;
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
                splitAtFirstAmbiguity();
            }
            if (len == MAX_FRAME) {
                overflow = true;
            } else {
                buf[len++] = (byte) b;
            }
        }
    }

    /**
     * Unescapes the frame starting at {@code data[from]} into {@code buf}, eight bytes a step between
     * escapes; returns the index of its closing flag (its length in {@link #unstuffed}), or -1 when
     * the chunk ends first, the frame is longer than {@link #MAX_FRAME} or it holds a {@code 7D 7E}:
     * those the state machine reads from {@code from} again, as if this had not run.
     *
     * <p>One way through for every frame, whatever a run met first: a special byte is the closing flag
     * or an escape, and an escape is always taken the same way. One that cannot be read here (the
     * chunk's last byte, or {@code 7D 7E}) only ends the scan, by a mask on its limit, not a branch of
     * its own; so the one way out but the flag is the scan finding nothing, which every chunk's end
     * takes. (A branch a run has not yet taken is compiled as a trap and, once taken, sends the method
     * back to be compiled again: the rare exits the loop had were two or three recompiles a JVM.)
     * Frames ending in a chunk's last eight bytes, or longer than {@code MAX_FRAME - 8}, go to the
     * state machine.
     */
    private int unstuff(byte[] data, int from, int end) {
        final byte[] out = buf;
        int j = from;
        int lag = from; // j minus the output index: the output lags the input by the escapes so far
        while (true) {
            // Clean words in a counted loop of its own: one induction variable, no safepoint poll, few live values.
            int limit = Math.min(end - 8, lag + MAX_FRAME - 8);
            long hit = 0;
            for (; j <= limit; j += 8) {
                long v = (long) LONGS.get(data, j);
                LONGS.set(out, j - lag, v); // bytes past a special one are overwritten or never read
                hit = specials(v);
                if (hit != 0) {
                    break;
                }
            }
            if (hit == 0) {
                return -1;
            }
            j += Long.numberOfTrailingZeros(hit) >>> 3; // at most the chunk's last byte
            if (data[j] == (byte) FLAG) {
                unstuffed = j - lag;
                return j;
            }
            byte x = data[Math.min(j + 1, end - 1)];
            out[j - lag] = (byte) (x ^ 0x20);
            // -1 when the escape is the chunk's last byte or x is a flag: lag then sinks far below the input, so
            // the next scan's limit is below j and it ends at once.
            int stop = ((((x ^ FLAG) & 0xFF) - 1) | (end - 2 - j)) >> 31;
            lag += 1 + (stop & (Integer.MIN_VALUE / 2));
            j += 2;
        }
    }

    /** Index of the first flag or escape byte in {@code data[from, limit)}, or {@code limit}; eight bytes a step. */
    static int nextSpecial(byte[] data, int from, int limit) {
        int i = from;
        for (; i + 8 <= limit; i += 8) {
            long hit = specials((long) LONGS.get(data, i));
            if (hit != 0) {
                return i + (Long.numberOfTrailingZeros(hit) >>> 3);
            }
        }
        for (; i < limit; i++) {
            byte x = data[i];
            if (x == (byte) FLAG || x == (byte) ESCAPE) {
                return i;
            }
        }
        return limit;
    }

    /**
     * The high bit of each byte of {@code v} that is a flag or an escape, exactly: bits 2-6 set and bit 7 clear (the
     * subtraction, which cannot borrow across bytes) picks 7C-7F, bit 0 unlike bit 1 picks 7D and 7E of those. Three
     * constants, so that the loops that call it keep their values in registers.
     */
    static long specials(long v) {
        return ~((SPECIAL_HIGH - (v & SPECIAL_BITS)) | v) & ((v ^ (v >>> 1)) << 7) & HIGHS;
    }

    private void finishFrame(long timeMicros) {
        // Each pending 7D 7E read as 0x5E until the CRC fits; failing that, as "broken frame, flag".
        while (ambiguous > 0 && !overflow && (escape || len < MIN_FRAME || !crcMatches(buf, 0, len))) {
            splitAtFirstAmbiguity();
        }
        if (overflow) {
            oversize++;
            listener.onRejected(frameStart, FrameListener.Rejection.OVERSIZE);
        } else if (escape && len > 0) { // a frame cut by a flag right after an escape
            if (len < MIN_FRAME) {
                shortFrames++;
            } else {
                crcErrors++;
                listener.onRejected(frameStart, FrameListener.Rejection.CRC);
            }
        } else {
            deliver(buf, 0, len, timeMicros);
        }
    }

    private static boolean crcMatches(byte[] src, int from, int n) {
        return Crc16.endsInOwnCrc(src, from, n);
    }

    /** One frame's unescaped content {@code src[from, from + n)}, CRC last: checked, parsed, delivered. */
    private void deliver(byte[] src, int from, int n, long timeMicros) {
        if (n == 0) {
            return; // back-to-back flags
        }
        if (n < MIN_FRAME) {
            shortFrames++;
            return;
        }
        if (!crcMatches(src, from, n)) {
            crcErrors++;
            listener.onRejected(frameStart, FrameListener.Rejection.CRC);
            return;
        }
        int end = from + n - 2;
        switch (src[from] & 0xFF) {
            case 0x42 -> packetFrame(src, from, Dialect.TINYOS1, Frame.Kind.PACKET, -1, from + 1, end, timeMicros);
            case 0x41 ->
                packetFrame(
                        src,
                        from,
                        Dialect.TINYOS1,
                        Frame.Kind.PACKET_ACK,
                        src[from + 1] & 0xFF,
                        from + 2,
                        end,
                        timeMicros);
            case 0x40 -> ackFrame(src, from, Dialect.TINYOS1, end, timeMicros);
            case 0x45 -> packetFrame(src, from, Dialect.TINYOS2, Frame.Kind.PACKET, -1, from + 1, end, timeMicros);
            case 0x44 ->
                packetFrame(
                        src,
                        from,
                        Dialect.TINYOS2,
                        Frame.Kind.PACKET_ACK,
                        src[from + 1] & 0xFF,
                        from + 2,
                        end,
                        timeMicros);
            case 0x43 -> ackFrame(src, from, Dialect.TINYOS2, end, timeMicros);
            default -> {
                unknownProtocol++;
                listener.onRejected(frameStart, FrameListener.Rejection.UNKNOWN_PROTOCOL);
                raw(src, from, end, timeMicros, "unknown protocol byte 0x" + hex2(src[from]));
            }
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

    private void ackFrame(byte[] src, int from, Dialect dialect, int end, long timeMicros) {
        if (end - from != 2) {
            malformed(
                    src,
                    from,
                    end,
                    timeMicros,
                    dialect.id() + " ack frame of " + (end - from) + " bytes, expected protocol byte and token");
            return;
        }
        frames++;
        listener.onFrame(new Frame(frameStart, timeMicros, Frame.Kind.ACK, dialect, src[from + 1] & 0xFF, null));
    }

    private void packetFrame(
            byte[] src, int from, Dialect dialect, Frame.Kind kind, int token, int p, int end, long timeMicros) {
        if (dialect == Dialect.TINYOS1) {
            int length = end - p - 5;
            if (length < 0 || (src[p + 4] & 0xFF) != length || length > Dialect.TINYOS1_MAX_PAYLOAD) {
                badPacket(src, from, dialect, p, end, timeMicros);
                return;
            }
            view.set(
                    frameStart,
                    timeMicros,
                    kind,
                    dialect,
                    token,
                    src,
                    from,
                    p + 5,
                    end,
                    src[p + 2] & 0xFF,
                    (src[p] & 0xFF) | (src[p + 1] & 0xFF) << 8,
                    Packet.NO_SRC,
                    src[p + 3] & 0xFF);
        } else {
            int length = end - p - 8;
            if (length < 0 || src[p] != 0x00 || (src[p + 5] & 0xFF) != length) {
                badPacket(src, from, dialect, p, end, timeMicros);
                return;
            }
            view.set(
                    frameStart,
                    timeMicros,
                    kind,
                    dialect,
                    token,
                    src,
                    from,
                    p + 8,
                    end,
                    src[p + 7] & 0xFF,
                    (src[p + 1] & 0xFF) << 8 | (src[p + 2] & 0xFF),
                    (src[p + 3] & 0xFF) << 8 | (src[p + 4] & 0xFF),
                    src[p + 6] & 0xFF);
        }
        frames++;
        packets++;
        listener.onPacket(view);
    }

    // Why a packet frame's header does not fit it, in the order the checks are made; apart from the
    // hot path above so that it stays small enough to be inlined.
    private void badPacket(byte[] src, int from, Dialect dialect, int p, int end, long timeMicros) {
        if (dialect == Dialect.TINYOS1) {
            int length = end - p < 5 ? -1 : src[p + 4] & 0xFF;
            if (length < 0) {
                malformed(
                        src,
                        from,
                        end,
                        timeMicros,
                        "TOS_Msg of " + (end - p) + " bytes is shorter than its 5-byte header");
            } else if (length != end - p - 5) {
                malformed(
                        src,
                        from,
                        end,
                        timeMicros,
                        "TOS_Msg length field " + length + " does not match its " + (end - p - 5) + " data bytes");
            } else {
                malformed(
                        src,
                        from,
                        end,
                        timeMicros,
                        "TOS_Msg of " + length + " data bytes, more than the " + Dialect.TINYOS1_MAX_PAYLOAD
                                + " of PROTOCOL.md");
            }
        } else if (end - p < 8) {
            malformed(
                    src,
                    from,
                    end,
                    timeMicros,
                    "serial packet of " + (end - p) + " bytes is shorter than its dispatch byte and 7-byte AM header");
        } else if (src[p] != 0x00) {
            unknownProtocol++; // a dispatch other than AM: not ours to read
            listener.onRejected(frameStart, FrameListener.Rejection.UNKNOWN_PROTOCOL);
            raw(src, from, end, timeMicros, "dispatch byte 0x" + hex2(src[p]) + " is not an AM packet (0x00)");
        } else {
            int length = src[p + 5] & 0xFF;
            malformed(
                    src,
                    from,
                    end,
                    timeMicros,
                    "serial AM length field " + length + " does not match its " + (end - p - 8) + " payload bytes");
        }
    }

    private void malformed(byte[] src, int from, int end, long timeMicros, String reason) {
        malformed++;
        listener.onRejected(frameStart, FrameListener.Rejection.MALFORMED);
        raw(src, from, end, timeMicros, reason);
    }

    private void raw(byte[] src, int from, int end, long timeMicros, String reason) {
        listener.onRawFrame(new RawFrame(frameStart, timeMicros, Arrays.copyOfRange(src, from, end), reason));
    }

    private static String hex2(byte b) {
        return HexFormat.of().withUpperCase().toHexDigits(b);
    }

    /** Bytes fed so far: the stream offset of the next byte. */
    public long position() {
        return position;
    }

    public DecoderCounters counters() {
        return new DecoderCounters(
                position - startPosition,
                frames,
                packets,
                crcErrors,
                oversize,
                unknownProtocol,
                malformed,
                shortFrames,
                noiseBytes);
    }
}
