package org.netconsole.core.msg;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.nio.ByteOrder;

/**
 * One field of a message payload or a line (PROTOCOL.md sections 4 and 5): its name as the protocol
 * and the dump format spell it, where it lies, how wide it is, whether it is signed, the range a
 * valid message holds, and the scale to its physical unit (xDm 0.1 m). Little-endian, as every
 * payload field is. The one definition the records, the codec, the dump writer and the summaries
 * read.
 *
 * @param name   the protocol's name, the dump format's key
 * @param label  how a range error names it ("event code 0 is outside 1..3")
 * @param offset byte offset in the payload or line
 * @param width  1, 2, 3 or 4 bytes
 * @param signed two's complement when true
 * @param min    the smallest valid value (the width's unless the protocol says more)
 * @param max    the largest valid value
 * @param scale  physical value per count (1 when the field is a count or an id)
 * @param unit   the physical unit of {@code value * scale}, "" when none
 */
public record Field(
        String name,
        String label,
        int offset,
        int width,
        boolean signed,
        long min,
        long max,
        double scale,
        String unit) {

    private static final VarHandle SHORTS =
            MethodHandles.byteArrayViewVarHandle(short[].class, ByteOrder.LITTLE_ENDIAN);

    static Field u8(String name, int offset) {
        return of(name, offset, 1, false);
    }

    static Field u16(String name, int offset) {
        return of(name, offset, 2, false);
    }

    static Field i16(String name, int offset) {
        return of(name, offset, 2, true);
    }

    static Field u24(String name, int offset) {
        return of(name, offset, 3, false);
    }

    static Field u32(String name, int offset) {
        return of(name, offset, 4, false);
    }

    private static Field of(String name, int offset, int width, boolean signed) {
        long span = 1L << (8 * width);
        return new Field(
                name, name, offset, width, signed, signed ? -span / 2 : 0, signed ? span / 2 - 1 : span - 1, 1, "");
    }

    /** The same field holding only {@code min..max}, named {@code label} in the error. */
    Field range(String label, long min, long max) {
        return new Field(name, label, offset, width, signed, min, max, scale, unit);
    }

    /** The same field with a physical scale and unit. */
    Field scaled(double scale, String unit) {
        return new Field(name, label, offset, width, signed, min, max, scale, unit);
    }

    /** Whether the protocol narrows the range the width allows (a reserved byte, a rate that is not 0). */
    boolean narrowed() {
        Field natural = of(name, offset, width, signed);
        return min != natural.min || max != natural.max;
    }

    /** The field's value in the payload or line that starts at {@code base}. */
    public long read(byte[] b, int base) {
        int i = base + offset;
        // The 16-bit fields first (ten of an EXFIL's thirteen reads): one test before their load, not two.
        if (width == 2) {
            int v = (short) SHORTS.get(b, i);
            return signed ? v : v & 0xFFFF;
        }
        if (width == 1) {
            return signed ? b[i] : b[i] & 0xFF;
        }
        // A u24 or u32 (one or none a message): its low half from bytes, so that the u16 loads stay at two sites (each
        // VarHandle site is a tree the JIT parses and a short decode compiles).
        int low = b[i] & 0xFF | (b[i + 1] & 0xFF) << 8;
        int high = width == 3 ? b[i + 2] & 0xFF : (short) SHORTS.get(b, i + 2);
        return (low & 0xFFFF | high << 16) & 0xFFFFFFFFL;
    }

    /** The value as an int (every field but a u32). */
    int readInt(byte[] b, int base) {
        return (int) read(b, base);
    }

    /** Writes {@code v} (already checked) at its place in the payload or line that starts at {@code base}. */
    void write(byte[] b, int base, long v) {
        for (int k = 0; k < width; k++) {
            b[base + offset + k] = (byte) (v >>> (8 * k));
        }
    }

    /** Why {@code v} is not a valid value, or null. */
    public String problem(long v) {
        if (v >= min && v <= max) {
            return null;
        }
        return min == max ? label + " is not " + min : label + " " + v + " is outside " + min + ".." + max;
    }

    /** Throws IllegalArgumentException with {@link #problem} when {@code v} is not valid. */
    void check(long v) {
        if (v < min || v > max) {
            throw new IllegalArgumentException(problem(v));
        }
    }

    /** {@code v} in the physical unit. */
    public double physical(long v) {
        return v * scale;
    }
}
