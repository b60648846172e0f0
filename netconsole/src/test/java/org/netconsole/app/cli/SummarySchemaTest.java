package org.netconsole.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** summary.json: one naming convention (snake_case), published as docs/summary.schema.json. */
class SummarySchemaTest {
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    Path dir;

    @Test
    void everyKeyIsSnakeCaseAndTheSchemaRefusesAnyOther() throws Exception {
        SimulatedLap lap = SimulatedLap.write(dir, 3);
        Path out = dir.resolve("out");
        DrCommandsTest.Run r = DrCommandsTest.run(
                "process",
                lap.capture().toString(),
                "--out",
                out.toString(),
                "--close-loop",
                "--control-point",
                "0:40,20",
                "--control-point",
                "100:60,30");
        assertThat(r.code()).as(r.err()).isZero(); // run() has checked it against the schema
        JsonNode sum = JSON.readTree(out.resolve(ProcessCommand.SUMMARY).toFile());
        assertThat(sum.at("/sessions/0/fit").isObject()).isTrue();
        assertThat(sum.at("/sessions/0/loop_closure").isObject()).isTrue();
        List<String> keys = new ArrayList<>();
        names(sum, "", keys);
        assertThat(keys).hasSizeGreaterThan(80).allMatch(k -> k.matches(".*/[a-z][a-z0-9_]*"), "snake_case");

        String good = JSON.writeValueAsString(sum);
        assertThat(DrCommandsTest.SUMMARY_SCHEMA.errors(good)).isEmpty();
        ObjectNode in = (ObjectNode) sum.at("/inputs/0");
        in.set("badFrames", in.remove("bad_frames")); // the old name
        List<String> errors = DrCommandsTest.SUMMARY_SCHEMA.errors(JSON.writeValueAsString(sum));
        assertThat(errors).anyMatch(e -> e.contains("badFrames")).anyMatch(e -> e.contains("bad_frames"));
    }

    /** Every field name's path, except inside the two maps whose keys are data (reasons in words, rule names). */
    private static void names(JsonNode n, String path, List<String> out) {
        if (n.isObject() && !path.endsWith("/bad_dump_line_reasons")) {
            n.fields().forEachRemaining(e -> {
                out.add(path + "/" + e.getKey());
                names(e.getValue(), path + "/" + e.getKey(), out);
            });
        } else if (n.isArray()) {
            for (JsonNode c : n) {
                names(c, path + "[]", out);
            }
        }
    }
}
