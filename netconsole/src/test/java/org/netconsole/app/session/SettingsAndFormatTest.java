package org.netconsole.app.session;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.prefs.Preferences;
import org.junit.jupiter.api.Test;
import org.netconsole.app.model.ModelSnapshot;
import org.netconsole.core.msg.Line;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.core.reassembly.SessionLines;

/** Settings and number formats, without a display. */
class SettingsAndFormatTest {

    @Test
    void savedKnobsAreKeyedByTheCapturesIdentityKeepOnlyWhatTheOperatorChangedAndIgnoreDamagedValues()
            throws Exception {
        Preferences p = new MemoryPreferences().node("org/netconsole/test/settings");
        try {
            Settings s = new Settings(p);
            assertThat(s.baud()).isEqualTo(57600);
            SessionIdentity day1 = new SessionIdentity(new SessionKey(0x8001, 1), 5_000, "0123456789ab");
            SessionIdentity day2 = new SessionIdentity(new SessionKey(0x8001, 1), 86_405_000, "ba9876543210");
            Knobs defaults = new Knobs(40, 20, 0.55, -1.7, -1.3, 0, 0);
            // nothing changed: nothing worth saving
            assertThat(SessionIdentity.Saved.diff(defaults, defaults, Instant.EPOCH))
                    .isNull();
            Knobs mine = defaults.with(Knobs.Knob.K, 0.5438)
                    .with(Knobs.Knob.ROTATION, 1.25)
                    .withLoopClosed(true);
            Instant at = Instant.parse("2026-12-13T14:05:00Z");
            SessionIdentity.Saved saved = SessionIdentity.Saved.diff(defaults, mine, at);
            assertThat(saved.values()).containsOnlyKeys(Knobs.Knob.K, Knobs.Knob.ROTATION);
            s.saveKnobs(day1, saved);
            SessionIdentity.Saved back = new Settings(p).savedKnobs(day1);
            assertThat(back).isEqualTo(saved);
            assertThat(back.savedAt()).isEqualTo(at);
            // restored over another capture's computed values: the offsets nobody turned are that capture's
            Knobs full = new Knobs(40, 20, 0.55, 0.8, 1.6, 0, 0);
            assertThat(back.over(full))
                    .isEqualTo(full.with(Knobs.Knob.K, 0.5438)
                            .with(Knobs.Knob.ROTATION, 1.25)
                            .withLoopClosed(true));
            // another day's session 1 of the same NavMote inherits nothing
            assertThat(s.savedKnobs(day2)).isNull();
            // forgotten when nothing differs any more
            s.saveKnobs(day1, null);
            assertThat(s.savedKnobs(day1)).isNull();
            // hand-edited values are ignored, so are the old per-session-number entries
            p.node("savedKnobs").put(day2.storageKey(), "saved=yesterday;K=0.5;loop=open");
            assertThat(s.savedKnobs(day2)).isNull();
            p.node("savedKnobs").put(day2.storageKey(), "saved=2026-12-13T14:05:00Z;KAY=0.5;loop=open");
            assertThat(s.savedKnobs(day2)).isNull();
            p.node("knobs").put("0x8001/1", "1.5,-2,0.52,-1.7,-1.3,3,-4.5");
            assertThat(s.savedKnobs(day2)).isNull();
            assertThat(day1.storageKey()).hasSizeLessThanOrEqualTo(Preferences.MAX_KEY_LENGTH);
            assertThat(s.exportFolder()).isNull();
            s.setExportFolder(Path.of("/data/exports"));
            assertThat(new Settings(p).exportFolder()).isEqualTo(Path.of("/data/exports"));
        } finally {
            p.removeNode();
        }
    }

    @Test
    void knobsAndLayoutAreStoredAsJsonAndTheOldPositionalValuesAreMigratedOnce() throws Exception {
        Preferences p = new MemoryPreferences().node("org/netconsole/test/settings-json");
        com.fasterxml.jackson.databind.ObjectMapper json = new com.fasterxml.jackson.databind.ObjectMapper();
        try {
            Settings s = new Settings(p);
            SessionIdentity id = new SessionIdentity(new SessionKey(0x8001, 1), 5_000, "0123456789ab");
            Instant at = Instant.parse("2026-12-13T14:05:00Z");
            s.saveKnobs(id, new SessionIdentity.Saved(java.util.Map.of(Knobs.Knob.K, 0.5438), true, at));
            var stored = json.readTree(p.node("savedKnobs").get(id.storageKey(), null));
            assertThat(stored.path("saved").asText()).isEqualTo("2026-12-13T14:05:00Z");
            assertThat(stored.path("knobs").path("K").asDouble()).isEqualTo(0.5438);
            assertThat(stored.path("loop_closed").asBoolean()).isTrue();

            // the format before JSON: read once, stored again as JSON
            p.node("savedKnobs").put(id.storageKey(), "saved=2026-12-13T14:05:00Z;K=0.5438;ROTATION=1.25;loop=closed");
            SessionIdentity.Saved old = s.savedKnobs(id);
            assertThat(old)
                    .isEqualTo(new SessionIdentity.Saved(
                            java.util.Map.of(Knobs.Knob.K, 0.5438, Knobs.Knob.ROTATION, 1.25), true, at));
            assertThat(json.readTree(p.node("savedKnobs").get(id.storageKey(), null))
                            .path("knobs")
                            .path("ROTATION")
                            .asDouble())
                    .isEqualTo(1.25);
            assertThat(new Settings(p).savedKnobs(id)).isEqualTo(old);
            // damaged JSON, an unknown knob, a bad time: the computed values
            for (String bad : new String[] {
                "{\"saved\":",
                "{\"saved\":\"2026-12-13T14:05:00Z\",\"knobs\":{\"KAY\":1}}",
                "{\"saved\":\"yesterday\",\"knobs\":{}}",
                "{\"knobs\":{\"K\":0.5}}"
            }) {
                p.node("savedKnobs").put(id.storageKey(), bad);
                assertThat(s.savedKnobs(id)).as(bad).isNull();
            }

            assertThat(s.layout()).isEmpty();
            p.put("layout", "10,20,1200,800,300"); // x,y,w,h,left before JSON
            assertThat(s.layout()).contains(new Settings.Layout(10, 20, 1200, 800, 300));
            assertThat(json.readTree(p.get("layout", "")).path("left_divider").asInt())
                    .isEqualTo(300);
            s.setLayout(new Settings.Layout(-5, 0, 1366, 768, 240));
            assertThat(new Settings(p).layout()).contains(new Settings.Layout(-5, 0, 1366, 768, 240));
            p.put("layout", "10,20,1200");
            assertThat(s.layout()).isEmpty();
            p.put("layout", "{\"x\":1}");
            assertThat(s.layout()).isEmpty(); // a field missing: the default layout
        } finally {
            p.removeNode();
        }
    }

    @Test
    void aCapturesIdentityIsItsHeaderTimeAndItsFirstLinesNotItsLength() {
        Line.Header h1 = new Line.Header(0, 0x8001, 3000, 400, 200, 5_000);
        Line.Header h2 = new Line.Header(0, 0x8001, 3000, 400, 200, 86_405_000); // the next day
        List<Line> first = new ArrayList<>();
        for (int i = 1; i < 40; i++) {
            first.add(new Line.Sample(
                    i % 2 == 1 ? Line.SampleKind.MAX : Line.SampleKind.MIN,
                    15 * i,
                    0,
                    0,
                    i % 2 == 1 ? 1250 : 780,
                    2000,
                    0,
                    4000));
        }
        SessionIdentity partial = SessionIdentity.of(lines(h1, first.subList(0, 12)));
        SessionIdentity full = SessionIdentity.of(lines(h1, first));
        SessionIdentity nextDay = SessionIdentity.of(lines(h2, first));
        assertThat(full).isEqualTo(partial); // the full capture of a walk opened partly before
        assertThat(nextDay).isNotEqualTo(full);
        assertThat(nextDay.storageKey()).isNotEqualTo(full.storageKey());
        assertThat(full.startGlobalMs()).isEqualTo(5_000);
        // other content in the first lines: another capture
        List<Line> other = new ArrayList<>(first);
        other.set(2, new Line.Sample(Line.SampleKind.MAX, 45, 0, 0, 1300, 2000, 0, 4000));
        assertThat(SessionIdentity.of(lines(h1, other))).isNotEqualTo(full);
    }

    private static SessionLines lines(Line.Header h, List<Line> rest) {
        List<Line> all = new ArrayList<>();
        all.add(h);
        all.addAll(rest);
        long[] seq = new long[all.size()];
        for (int i = 0; i < seq.length; i++) {
            seq[i] = i;
        }
        return new SessionLines(new SessionKey(0x8001, 1), all, seq, null);
    }

    @Test
    void formatsCarryTheirUnits() {
        assertThat(Format.bytes(12_400)).isEqualTo("12.4 kB");
        assertThat(Format.duration(75)).isEqualTo("1 min 15 s");
        assertThat(Format.duration(3 * 3600 + 120)).isEqualTo("3 h 02 min");
        assertThat(Format.metres(1234)).isEqualTo("1.23 km");
        assertThat(Format.ago(-1, 5)).isEqualTo("never");
        assertThat(ModelSnapshot.EMPTY.linesExpected()).isZero();
        assertThat(Format.clockDuration(245)).isEqualTo("4:05");
        assertThat(Format.clockDuration(3729)).isEqualTo("1:02:09");
    }
}
