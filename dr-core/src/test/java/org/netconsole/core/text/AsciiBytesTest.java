package org.netconsole.core.text;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/** Text as bytes: numbers as Long.toString and Integer.toString write them, hex, JSON strings as Jackson escapes them. */
class AsciiBytesTest {
    @Test
    void integersAreWrittenAsLongToStringWrites() {
        long[] edge = {
            0,
            1,
            9,
            10,
            99,
            100,
            -1,
            -10,
            999_999_999_999_999_999L,
            1_000_000_000_000_000_000L,
            Long.MAX_VALUE,
            Long.MIN_VALUE,
            Long.MIN_VALUE + 1,
            Integer.MAX_VALUE,
            Integer.MIN_VALUE
        };
        for (long v : edge) {
            assertThat(text(new AsciiBytes(1).append(v))).isEqualTo(Long.toString(v));
        }
        SplittableRandom r = new SplittableRandom(13);
        for (int i = 0; i < 10_000; i++) {
            long v = r.nextLong() >> r.nextInt(64);
            assertThat(text(new AsciiBytes(4).append(v))).isEqualTo(Long.toString(v));
        }
    }

    @Test
    void intsAreWrittenAsIntegerToStringWrites() {
        int[] edge = {
            0, 9, 10, 99, 100, 999_999, 1_000_000, -1, Integer.MAX_VALUE, Integer.MIN_VALUE, Integer.MIN_VALUE + 1
        };
        for (int v : edge) {
            assertThat(new AsciiBytes(1).append(v).toString()).isEqualTo(Integer.toString(v));
        }
        SplittableRandom r = new SplittableRandom(5);
        for (int i = 0; i < 10_000; i++) {
            int v = r.nextInt() >> r.nextInt(32);
            assertThat(new AsciiBytes(2).append(v).toString()).isEqualTo(Integer.toString(v));
        }
    }

    /**
     * The table writer copies four digits whatever a number's length: the bytes past a short number must be
     * overwritten by what follows, in one buffer of many numbers, at every digit count and either sign.
     */
    @Test
    void numbersInARunAreEachWrittenAsIntegerToStringWrites() {
        AsciiBytes b = new AsciiBytes(16);
        StringBuilder expected = new StringBuilder();
        for (int v = -100_000; v <= 100_000; v++) {
            b.append(v).append(',');
            expected.append(v).append(',');
        }
        for (int p = 1; p <= 1_000_000_000; p *= 10) {
            for (int v : new int[] {p - 1, p, p + 1, -p + 1, -p, -p - 1, 99_999_999 + p, 100_000_000 - p}) {
                b.append(v).append((long) v).append(';');
                expected.append(v).append(v).append(';');
            }
        }
        assertThat(b.toString()).isEqualTo(expected.toString());
    }

    @Test
    void textHexAndJsonStrings() {
        AsciiBytes b = new AsciiBytes(1)
                .append("t_s,")
                .append(true)
                .append(',')
                .append(false)
                .append(',')
                .appendHex(0xA7)
                .append(',')
                .appendHex32(0x0012ABCD)
                .append(',')
                .appendHex(new byte[] {0, 0x7E, (byte) 0xFF})
                .append(',')
                .appendJsonString("a\"b\\c\n\u0001\u00e9\ud83d\ude00");
        assertThat(b.toString())
                .isEqualTo("t_s,true,false,a7,0012abcd,007eff,\"a\\\"b\\\\c\\n\\u0001\u00e9\ud83d\ude00\"");
        assertThat(b.toByteArray()).isEqualTo(b.toString().getBytes(StandardCharsets.UTF_8));
        int n = b.size();
        b.reset();
        char[] c = new char[7];
        b.append("x,").append(-12L).append(',').append(3).getChars(2, c);
        assertThat(new String(c, 0, 5)).isEqualTo("-12,3");
        b.reset();
        assertThat(b.size()).isZero().isLessThan(n);
    }

    private static String text(AsciiBytes t) {
        return t.toString();
    }
}
