package org.netconsole.maps.export;

import static org.assertj.core.api.Assertions.assertThat;

import java.math.BigDecimal;
import java.math.RoundingMode;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.netconsole.core.text.AsciiBytes;

/** The trajectory files' fixed decimals: half-up, every place written. */
class DecimalsTest {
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
            assertThat(text(Decimals.fixed(new AsciiBytes(2), v, d)))
                    .as("%s to %d", v, d)
                    .isEqualTo(want);
        }
        assertThat(text(Decimals.fixed(new AsciiBytes(8), -0.0004, 3))).isEqualTo("0.000");
        assertThat(text(Decimals.fixed(new AsciiBytes(8), 1.5, 3))).isEqualTo("1.500");
    }

    private static String text(AsciiBytes t) {
        char[] c = new char[t.size()];
        t.getChars(0, c);
        return new String(c);
    }
}
