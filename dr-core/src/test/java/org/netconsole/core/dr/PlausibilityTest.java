package org.netconsole.core.dr;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.netconsole.core.dr.Plausibility.Severity;

class PlausibilityTest {

    private static Severity k(double v) {
        return Plausibility.k(v).map(Plausibility.Finding::severity).orElse(null);
    }

    @Test
    void kIsRefusedWhenNoWalkerHasItAndWarnedOutsideTheUsualRange() {
        assertThat(k(0)).isEqualTo(Severity.IMPOSSIBLE);
        assertThat(k(-0.5)).isEqualTo(Severity.IMPOSSIBLE);
        assertThat(k(50)).isEqualTo(Severity.IMPOSSIBLE);
        assertThat(k(Double.NaN)).isEqualTo(Severity.IMPOSSIBLE);
        assertThat(k(Double.POSITIVE_INFINITY)).isEqualTo(Severity.IMPOSSIBLE);
        assertThat(k(0.034)).isEqualTo(Severity.IMPLAUSIBLE);
        assertThat(k(0.9)).isEqualTo(Severity.IMPLAUSIBLE);
        assertThat(k(3.0)).isEqualTo(Severity.IMPLAUSIBLE);
        assertThat(k(0.3)).isNull();
        assertThat(k(0.55)).isNull();
        assertThat(k(0.8)).isNull();
        assertThat(Plausibility.k(50).orElseThrow().message()).contains("K 50").contains("0 < K <= 3");
    }

    @Test
    void anglesOutsideMinus180To360AreRefused() {
        assertThat(Plausibility.angle(-180)).isEmpty();
        assertThat(Plausibility.angle(359.9)).isEmpty();
        assertThat(Plausibility.angle(360)).isEmpty();
        assertThat(Plausibility.angle(400).orElseThrow().impossible()).isTrue();
        assertThat(Plausibility.angle(-181).orElseThrow().impossible()).isTrue();
        assertThat(Plausibility.angle(Double.POSITIVE_INFINITY).orElseThrow().message())
                .contains("Infinity");
    }

    @Test
    void meanStepLength() {
        assertThat(Plausibility.meanStepLength(0.045).orElseThrow().impossible())
                .isTrue(); // 75 m over a 1.2 km walk
        assertThat(Plausibility.meanStepLength(3.0).orElseThrow().impossible()).isTrue();
        assertThat(Plausibility.meanStepLength(0.25).orElseThrow().severity()).isEqualTo(Severity.IMPLAUSIBLE);
        assertThat(Plausibility.meanStepLength(1.3).orElseThrow().severity()).isEqualTo(Severity.IMPLAUSIBLE);
        assertThat(Plausibility.meanStepLength(0.3)).isEmpty();
        assertThat(Plausibility.meanStepLength(0.74)).isEmpty();
        assertThat(Plausibility.meanStepLength(1.2)).isEmpty();
    }

    @Test
    void aFitThatMovesKByMoreThan20PercentOrTheRotationByMoreThan30DegIsWarned() {
        // the README's old control-point example: K 0.539 -> 1.16, rotation -2.4 -> 94
        Plausibility.Finding f = Plausibility.fit(0.539, 1.1626, -2.4, 93.97).orElseThrow();
        assertThat(f.severity()).isEqualTo(Severity.IMPLAUSIBLE);
        assertThat(f.message()).contains("K by +116 %").contains("rotation by +96.4 deg");
        assertThat(Plausibility.fit(0.55, 0.55 * 1.19, 0, 29)).isEmpty();
        assertThat(Plausibility.fit(0.55, 0.55 * 0.79, 0, 0).orElseThrow().message())
                .contains("K by -21 %")
                .doesNotContain("rotation");
        assertThat(Plausibility.fit(0.55, 0.55, 0, -31).orElseThrow().message())
                .contains("rotation by -31.0 deg")
                .doesNotContain("K by");
        // the rotation change is the short way round
        assertThat(Plausibility.fit(0.55, 0.55, 350, 10)).isEmpty();
        assertThat(Plausibility.fit(0.55, 0.55, 170, -170)).isEmpty();
    }

    @Test
    void timesOutsideTheSessionAreRefused() {
        assertThat(Plausibility.timeInSession(0, 927.5)).isEmpty();
        assertThat(Plausibility.timeInSession(928, 927.5)).isEmpty(); // within the slack
        assertThat(Plausibility.timeInSession(99999, 927.5).orElseThrow().message())
                .isEqualTo("t = 99999 s is after the session ended (its last line is at 927.5 s)");
        assertThat(Plausibility.timeInSession(-1, 927.5).orElseThrow().impossible())
                .isTrue();
        assertThat(Plausibility.timeInSession(Double.NaN, 927.5).orElseThrow().impossible())
                .isTrue();
    }

    @Test
    void numbersInMessages() {
        assertThat(Plausibility.num(99999)).isEqualTo("99999");
        assertThat(Plausibility.num(0.55)).isEqualTo("0.55");
        assertThat(Plausibility.num(0.045837)).isEqualTo("0.04584");
        assertThat(Plausibility.num(1216.6)).isEqualTo("1217");
        assertThat(Plausibility.num(-3.5)).isEqualTo("-3.5");
    }
}
