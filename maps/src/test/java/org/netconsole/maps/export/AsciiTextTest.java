package org.netconsole.maps.export;

import static org.assertj.core.api.Assertions.assertThat;

import java.math.BigDecimal;
import java.math.RoundingMode;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/** The trajectory files' numbers as bytes: the text of Long.toString and of half-up fixed decimals. */
class AsciiTextTest {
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
            assertThat(text(new AsciiText(1).append(v))).isEqualTo(Long.toString(v));
        }
        SplittableRandom r = new SplittableRandom(13);
        for (int i = 0; i < 10_000; i++) {
            long v = r.nextLong() >> r.nextInt(64);
            assertThat(text(new AsciiText(4).append(v))).isEqualTo(Long.toString(v));
        }
    }

    @Test
    void fixedDecimalsRoundHalfUpAndKeepEveryPlace() {
        SplittableRandom r = new SplittableRandom(7);
        for (int i = 0; i < 10_000; i++) {
            double v = (r.nextDouble() - 0.5) * Math.pow(10, r.nextInt(7));
            int d = r.nextInt(9);
            String want = new BigDecimal(Math.round(Math.abs(v) * Math.pow(10, d)))
                    .movePointLeft(d)
                    .setScale(d, RoundingMode.UNNECESSARY)
                    .toPlainString();
            if (v < 0 && !want.matches("[0.]+")) {
                want = "-" + want;
            }
            assertThat(text(Decimals.fixed(new AsciiText(2), v, d)))
                    .as("%s to %d", v, d)
                    .isEqualTo(want);
        }
        assertThat(text(Decimals.fixed(new AsciiText(8), -0.0004, 3))).isEqualTo("0.000");
        assertThat(text(Decimals.fixed(new AsciiText(8), 1.5, 3))).isEqualTo("1.500");
        assertThat(text(new AsciiText(1).append("t_s,").append(true).append(',').append(false)))
                .isEqualTo("t_s,true,false");
    }

    private static String text(AsciiText t) {
        char[] c = new char[t.length()];
        t.getChars(0, c);
        return new String(c);
    }
}
