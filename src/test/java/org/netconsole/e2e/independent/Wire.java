package org.netconsole.e2e.independent;

import java.io.ByteArrayOutputStream;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;

/**
 * Framing written from PROTOCOL.md section 2 alone (no dr-core code): CRC-16/XMODEM bit by bit,
 * HDLC-like escaping, the TinyOS 1.x and 2.x packet headers, and a builder for a UART byte stream
 * that remembers every frame a conforming decoder must accept (the conformance truth).
 */
final class Wire {
    static final int FLAG = 0x7E;
    static final int ESC = 0x7D;
    static final int GROUP = 0x7D; // default group: it must itself be escaped on the wire

    enum Dialect {
        TINYOS1,
        TINYOS2
    }

    /** A frame the decoder must report, exactly as PROTOCOL.md names its fields. */
    record Sent(long offset, String dialect, int am, int dest, Integer src, int group, byte[] payload) {}

    private Wire() {}

    static int crc(byte[] b, int from, int to) {
        int crc = 0;
        for (int i = from; i < to; i++) {
            crc ^= (b[i] & 0xFF) << 8;
            for (int k = 0; k < 8; k++) {
                crc = (crc & 0x8000) != 0 ? ((crc << 1) ^ 0x1021) & 0xFFFF : (crc << 1) & 0xFFFF;
            }
        }
        return crc;
    }

    /** Unescaped frame content: protocol byte, header, payload (no CRC). */
    static byte[] content(Dialect d, int am, int dest, int src, int group, byte[] payload) {
        ByteArrayOutputStream o = new ByteArrayOutputStream();
        if (d == Dialect.TINYOS1) {
            o.write(0x42);
            o.write(dest & 0xFF);
            o.write(dest >>> 8);
            o.write(am);
            o.write(group);
            o.write(payload.length);
        } else {
            o.write(0x45);
            o.write(0x00);
            o.write(dest >>> 8);
            o.write(dest & 0xFF);
            o.write(src >>> 8);
            o.write(src & 0xFF);
            o.write(payload.length);
            o.write(group);
            o.write(am);
        }
        o.writeBytes(payload);
        return o.toByteArray();
    }

    /** Escaped bytes between the flags (content + CRC LSB first); {@code extraEscapes} escapes other bytes at random. */
    static byte[] escapedBody(byte[] content, Random rnd, double extraEscapes) {
        int c = crc(content, 0, content.length);
        byte[] all = java.util.Arrays.copyOf(content, content.length + 2);
        all[content.length] = (byte) c;
        all[content.length + 1] = (byte) (c >>> 8);
        ByteArrayOutputStream o = new ByteArrayOutputStream();
        for (byte x : all) {
            int v = x & 0xFF;
            // 0x5E cannot be escaped: 0x5E ^ 0x20 is the flag itself
            if (v == FLAG || v == ESC || (v != 0x5E && rnd != null && rnd.nextDouble() < extraEscapes)) {
                o.write(ESC);
                o.write(v ^ 0x20);
            } else {
                o.write(v);
            }
        }
        return o.toByteArray();
    }

    /** True if the bytes between two flags would pass as a frame (>= 4 unescaped bytes with a good CRC). */
    static boolean passes(byte[] body, int from, int to) {
        ByteArrayOutputStream u = new ByteArrayOutputStream();
        for (int i = from; i < to; i++) {
            int v = body[i] & 0xFF;
            if (v == ESC) {
                if (i + 1 >= to) {
                    return false;
                }
                u.write((body[++i] & 0xFF) ^ 0x20);
            } else {
                u.write(v);
            }
        }
        byte[] b = u.toByteArray();
        if (b.length < 4 || b.length > 256) {
            return false;
        }
        int c = crc(b, 0, b.length - 2);
        return (b[b.length - 2] & 0xFF) == (c & 0xFF) && (b[b.length - 1] & 0xFF) == (c >>> 8);
    }

    /** True if any flag-delimited piece of {@code bytes} would pass as a frame. */
    static boolean anyPiecePasses(byte[] bytes) {
        int start = 0;
        for (int i = 0; i <= bytes.length; i++) {
            if (i == bytes.length || (bytes[i] & 0xFF) == FLAG) {
                if (passes(bytes, start, i)) {
                    return true;
                }
                start = i + 1;
            }
        }
        return false;
    }

    /**
     * A UART stream: good frames (recorded as {@link Sent}), corrupted frames, noise, a mid-frame start
     * and end. Everything that is not a good frame is checked not to pass by accident, so the truth
     * is exact.
     */
    static final class Stream {
        private final ByteArrayOutputStream out = new ByteArrayOutputStream();
        private final List<Sent> sent = new ArrayList<>();
        private final Random rnd;
        private final double extraEscapes;
        private int corrupted;
        private int noiseBursts;
        /** Whether the last byte written is a closing flag a following frame could share. */
        private boolean lastWasFlag;

        Stream(Random rnd, double extraEscapes) {
            this.rnd = rnd;
            this.extraEscapes = extraEscapes;
        }

        /** Starts mid-frame: the tail of a frame whose head the capture missed. */
        void startMidFrame(byte[] content) {
            byte[] body = escapedBody(content, rnd, 0);
            int cut = 1 + rnd.nextInt(body.length - 2);
            byte[] tail = java.util.Arrays.copyOfRange(body, cut, body.length);
            if (anyPiecePasses(tail)) {
                return;
            }
            out.writeBytes(tail);
            out.write(FLAG);
            lastWasFlag = true;
        }

        /** A good frame; {@code shareFlag} lets it open on the previous frame's closing flag. */
        boolean frame(Dialect d, int am, int dest, int src, int group, byte[] payload, boolean shareFlag) {
            byte[] body = escapedBody(content(d, am, dest, src, group, payload), rnd, extraEscapes);
            long offset;
            if (shareFlag && lastWasFlag) {
                offset = out.size() - 1;
            } else {
                offset = out.size();
                out.write(FLAG);
            }
            out.writeBytes(body);
            out.write(FLAG);
            lastWasFlag = true;
            sent.add(new Sent(
                    offset,
                    d == Dialect.TINYOS1 ? "tinyos1" : "tinyos2",
                    am,
                    dest,
                    d == Dialect.TINYOS1 ? null : src,
                    group,
                    payload.clone()));
            return true;
        }

        /** A frame damaged on the wire (1..3 byte errors); retried until no piece of it passes. */
        void corruptedFrame(Dialect d, int am, int dest, int src, int group, byte[] payload) {
            byte[] body = escapedBody(content(d, am, dest, src, group, payload), rnd, extraEscapes);
            for (int attempt = 0; attempt < 20; attempt++) {
                byte[] bad = body.clone();
                int errors = 1 + rnd.nextInt(3);
                for (int e = 0; e < errors; e++) {
                    int i = rnd.nextInt(bad.length);
                    bad[i] ^= (byte) (1 << rnd.nextInt(8));
                }
                byte[] framed = new byte[bad.length + 2];
                framed[0] = (byte) FLAG;
                System.arraycopy(bad, 0, framed, 1, bad.length);
                framed[framed.length - 1] = (byte) FLAG;
                if (!anyPiecePasses(framed)) {
                    out.writeBytes(framed);
                    lastWasFlag = true;
                    corrupted++;
                    return;
                }
            }
        }

        /** Line noise between frames, possibly containing flags; never forms a passing frame with its neighbours. */
        void noise(int n) {
            for (int attempt = 0; attempt < 50; attempt++) {
                byte[] junk = new byte[n];
                rnd.nextBytes(junk);
                // noise sits between the last closing flag and the next opening flag: check that span
                byte[] span = new byte[n + 2];
                span[0] = (byte) FLAG;
                System.arraycopy(junk, 0, span, 1, n);
                span[n + 1] = (byte) FLAG;
                if (!anyPiecePasses(span)) {
                    out.writeBytes(junk);
                    lastWasFlag = n > 0 && (junk[n - 1] & 0xFF) == FLAG;
                    noiseBursts++;
                    return;
                }
            }
        }

        /** An over-long junk frame (more than 256 unescaped bytes between flags). */
        void oversize(int n) {
            byte[] junk = new byte[n];
            for (int i = 0; i < n; i++) {
                int v;
                do {
                    v = rnd.nextInt(256);
                } while (v == FLAG || v == ESC);
                junk[i] = (byte) v;
            }
            out.write(FLAG);
            out.writeBytes(junk);
            out.write(FLAG);
            lastWasFlag = true;
        }

        /** Ends mid-frame: the head of a frame the capture cut off. */
        void endMidFrame(byte[] content) {
            byte[] body = escapedBody(content, rnd, 0);
            out.write(FLAG);
            out.write(body, 0, 1 + rnd.nextInt(body.length - 2));
            lastWasFlag = false;
        }

        byte[] bytes() {
            return out.toByteArray();
        }

        List<Sent> sent() {
            return sent;
        }

        int corrupted() {
            return corrupted;
        }

        int noiseBursts() {
            return noiseBursts;
        }
    }
}
