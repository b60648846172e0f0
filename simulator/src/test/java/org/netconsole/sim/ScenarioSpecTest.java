package org.netconsole.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.netconsole.sim.site.Vec2;
import org.netconsole.sim.walker.WalkPlan;

/** ScenarioSpec is built by named values: the builder, and the withers through it. */
class ScenarioSpecTest {

    @Test
    void theBuilderNamesEveryValueAndKeepsTheOthers() {
        ScenarioSpec track = ScenarioSpec.track(3);
        assertThat(ScenarioSpec.builder(ScenarioSpec.Scenario.TRACK).laps(3).build())
                .isEqualTo(track);
        assertThat(track.toBuilder().build()).isEqualTo(track);

        ScenarioSpec changed = track.toBuilder()
                .pace(1.2)
                .navmote(0x8003)
                .session(7)
                .initialStandS(2)
                .finalStandS(30)
                .surfaceGain(1.05)
                .paceChanges(List.of(new WalkPlan.PaceChange(100, 0.8)))
                .build();
        assertThat(changed.pace()).isEqualTo(1.2);
        assertThat(changed.navmote()).isEqualTo(0x8003);
        assertThat(changed.session()).isEqualTo(7);
        assertThat(changed.initialStandS()).isEqualTo(2);
        assertThat(changed.finalStandS()).isEqualTo(30);
        assertThat(changed.surfaceGain()).isEqualTo(1.05);
        assertThat(changed.paceChanges()).hasSize(1);
        // the rest stays the track's
        assertThat(changed.toBuilder()
                        .pace(1)
                        .navmote(ScenarioSpec.DEFAULT_NAVMOTE)
                        .session(1)
                        .initialStandS(5)
                        .finalStandS(15)
                        .surfaceGain(1)
                        .paceChanges(List.of())
                        .build())
                .isEqualTo(track);
        // the withers are the builder's
        assertThat(track.withPace(1.2)
                        .withNavMote(0x8003, 7)
                        .withStands(2, 30)
                        .withSurfaceGain(1.05)
                        .withPaceChanges(List.of(new WalkPlan.PaceChange(100, 0.8))))
                .isEqualTo(changed);
        assertThat(ScenarioSpec.circle(6, 2).radiusM()).isEqualTo(6);
        assertThat(ScenarioSpec.lowerBack().calibrationWalk()).isFalse();
    }

    @Test
    void buildChecksTheValues() {
        assertThatThrownBy(() -> ScenarioSpec.builder(ScenarioSpec.Scenario.TRACK)
                        .laps(0)
                        .build())
                .hasMessageContaining("laps 0");
        assertThatThrownBy(() ->
                        ScenarioSpec.builder(ScenarioSpec.Scenario.POLYLINE).build())
                .hasMessageContaining("at least two points");
        assertThat(ScenarioSpec.builder(ScenarioSpec.Scenario.POLYLINE)
                        .points(List.of(new Vec2(0, 0), new Vec2(10, 0)))
                        .build())
                .isEqualTo(ScenarioSpec.polyline(List.of(new Vec2(0, 0), new Vec2(10, 0))));
    }
}
