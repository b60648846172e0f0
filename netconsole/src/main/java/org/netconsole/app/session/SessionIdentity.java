package org.netconsole.app.session;

import java.nio.ByteBuffer;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.time.Instant;
import java.util.HexFormat;
import org.netconsole.core.msg.Line;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.core.reassembly.SessionLines;

/**
 * Which capture a session is, beyond its NavMote and session number (a NavMote starts at session 1
 * again every day): the session start time of its header (global ms) and a digest of its first lines.
 * Knobs saved for one capture are offered again only for the same walk: the full capture of a walk
 * whose first part was opened before has the same first lines, another day's session 1 does not.
 *
 * @param key            NavMote and session number
 * @param startGlobalMs  the header's session start time (network global time, ms), or -1 without a header
 * @param digest         12 hex digits of SHA-256 over the lines with lineSeq below {@value #DIGEST_LINES}
 */
public record SessionIdentity(SessionKey key, long startGlobalMs, String digest) {
    /** The digest covers lineSeq 0..7: the header and the calibration walk's first extrema. */
    public static final int DIGEST_LINES = 8;

    public static SessionIdentity of(SessionLines s) {
        MessageDigest md;
        try {
            md = MessageDigest.getInstance("SHA-256");
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException(e); // every JDK has SHA-256
        }
        ByteBuffer seq = ByteBuffer.allocate(Long.BYTES);
        for (int i = 0; i < s.size() && s.seq()[i] < DIGEST_LINES; i++) {
            md.update(seq.clear().putLong(s.seq()[i]).array());
            md.update(s.lines().get(i).encode());
        }
        long start = s.header().map(Line.Header::sessionStartGlobalMs).orElse(-1L);
        return new SessionIdentity(s.key(), start, HexFormat.of().formatHex(md.digest(), 0, 6));
    }

    /** A preferences key (at most 80 characters): {@code 8001-1-<start>-<digest>}. */
    public String storageKey() {
        return key.label() + "-" + (startGlobalMs < 0 ? "nohdr" : Long.toString(startGlobalMs)) + "-" + digest;
    }

    /** "0x8001 session 1, started at 12345.678 s network time": for tooltips. */
    public String describe() {
        return Format.session(key)
                + (startGlobalMs < 0
                        ? " (no header received)"
                        : String.format(
                                java.util.Locale.ROOT, ", started at %.3f s network time", startGlobalMs / 1000.0))
                + ", lines digest " + digest;
    }

    /** Knobs the operator saved for one capture: only those that differ from the computed values. */
    public record Saved(java.util.Map<Knobs.Knob, Double> values, boolean loopClosed, Instant savedAt) {
        public Saved {
            java.util.EnumMap<Knobs.Knob, Double> m = new java.util.EnumMap<>(Knobs.Knob.class);
            m.putAll(values);
            values = java.util.Collections.unmodifiableMap(m);
        }

        /** What {@code k} changed from {@code defaults}, or null when nothing (nothing worth saving). */
        public static Saved diff(Knobs defaults, Knobs k, Instant now) {
            java.util.EnumMap<Knobs.Knob, Double> v = new java.util.EnumMap<>(Knobs.Knob.class);
            for (Knobs.Knob knob : Knobs.Knob.values()) {
                if (k.get(knob) != defaults.get(knob)) {
                    v.put(knob, k.get(knob));
                }
            }
            return v.isEmpty() && !k.loopClosed() ? null : new Saved(v, k.loopClosed(), now);
        }

        /** These values over {@code defaults}: the knobs nobody turned keep the computed values. */
        public Knobs over(Knobs defaults) {
            Knobs k = defaults.withLoopClosed(loopClosed);
            for (var e : values.entrySet()) {
                k = k.with(e.getKey(), e.getValue());
            }
            return k;
        }
    }
}
