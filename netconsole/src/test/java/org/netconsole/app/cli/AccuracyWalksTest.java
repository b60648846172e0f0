package org.netconsole.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.netconsole.sim.MagneticDisturbances;

/** accuracy --walks: which scenario and which magnetic environment each walk name means. */
class AccuracyWalksTest {
    @Test
    void buildingCleanIsTheBuildingWithoutEvenTheSitesSteel() {
        assertThat(AccuracyCommand.walkSpec("building-clean")).isEqualTo(AccuracyCommand.walkSpec("building"));
        assertThat(AccuracyCommand.walkMagnetics("building-clean")).isEqualTo(MagneticDisturbances.NONE);
        assertThat(AccuracyCommand.walkMagnetics("building")).isEqualTo(MagneticDisturbances.SITE);
        assertThat(AccuracyCommand.walkMagnetics("letter-n")).isEqualTo(MagneticDisturbances.SITE);
    }
}
