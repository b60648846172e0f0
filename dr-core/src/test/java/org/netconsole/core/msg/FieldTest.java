package org.netconsole.core.msg;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

class FieldTest {

    /** PROTOCOL.md's little-endian fields, one byte at a time: what {@link Field#read} must give. */
    private static long reference(Field f, byte[] b, int base) {
        long v = 0;
        for (int k = 0; k < f.width(); k++) {
            v |= (long) (b[base + f.offset() + k] & 0xFF) << (8 * k);
        }
        int bits = 8 * f.width();
        return f.signed() && (v >>> (bits - 1)) != 0 ? v - (1L << bits) : v;
    }

    @Test
    void readsEveryWidthSignedAndUnsignedAtAnyPlace() {
        Random rnd = new Random(5);
        byte[] b = new byte[40];
        List<Field> fields =
                List.of(Field.u8("a", 3), Field.u16("b", 5), Field.i16("c", 7), Field.u24("d", 9), Field.u32("e", 12));
        for (int round = 0; round < 20_000; round++) {
            rnd.nextBytes(b);
            int base = rnd.nextInt(0, 24);
            for (Field f : fields) {
                assertThat(f.read(b, base)).as(f.name()).isEqualTo(reference(f, b, base));
            }
        }
        // the extremes of each width, and a u32 field's top bit (no sign)
        byte[] ff = {(byte) 0xFF, (byte) 0xFF, (byte) 0xFF, (byte) 0xFF};
        assertThat(Field.u32("x", 0).read(ff, 0)).isEqualTo(0xFFFFFFFFL);
        assertThat(Field.u24("x", 0).read(ff, 0)).isEqualTo(0xFFFFFF);
        assertThat(Field.i16("x", 2).read(ff, 0)).isEqualTo(-1);
        assertThat(Field.u16("x", 1).read(ff, 0)).isEqualTo(0xFFFF);
        assertThat(Field.u8("x", 3).read(ff, 0)).isEqualTo(0xFF);
    }
}
