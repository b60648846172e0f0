package org.netconsole.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.ByteArrayOutputStream;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.Main;

/** summary.json written without a mapper: the bytes of Jackson's INDENT_OUTPUT, whatever the tree holds. */
@Timeout(value = 120, unit = TimeUnit.SECONDS)
class PrettyJsonTest {
    private static final ObjectMapper JACKSON = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);

    @TempDir
    Path dir;

    record Pair(int a, String b) {}

    private static byte[] jackson(JsonNode n) throws Exception {
        return JACKSON.writeValueAsBytes(n);
    }

    private static byte[] ours(JsonNode n) throws Exception {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        PrettyJson.write(out, n);
        return out.toByteArray();
    }

    @Test
    void everyKindOfNodeTheSummaryHoldsIsWrittenAsJacksonWritesIt() throws Exception {
        ObjectNode root = JsonNodeFactory.instance.objectNode();
        root.put("text", "plain").put("escapes", "q\" b\\ n\n t\t r\r f\f b\b nul\u0000 us\u001f del\u007f /");
        root.put("unicode", "Zürich 東京 \uD83D\uDE00");
        root.put("lone surrogate", "a\uD800b").put("lone low surrogate", "\uDC00 end");
        root.put("int", 42).put("negative", -7).put("long", Long.MIN_VALUE).put("max", Long.MAX_VALUE);
        root.put("true", true).put("false", false).putNull("null");
        root.putObject("empty object");
        root.putArray("empty array");
        ArrayNode d = root.putArray("doubles");
        for (double v : new double[] {
            0.0,
            -0.0,
            1.0,
            -1.5,
            0.1,
            1e-3,
            9.999e-4,
            1e7,
            1.0e21,
            123456789.123,
            Math.PI,
            Double.MIN_VALUE,
            Double.MAX_VALUE,
            Double.NaN,
            Double.POSITIVE_INFINITY,
            Double.NEGATIVE_INFINITY
        }) {
            d.add(v);
        }
        Random r = new Random(7);
        for (int i = 0; i < 2000; i++) {
            d.add(Double.longBitsToDouble(r.nextLong()));
            d.add(r.nextGaussian() * Math.pow(10, r.nextInt(30) - 15));
        }
        ArrayNode nested = root.putArray("nested");
        nested.addArray().add(1.25).add(2);
        nested.addArray();
        nested.addObject().put("a", 1).putObject("b").putArray("c").addObject();
        nested.addObject();
        ObjectNode deep = root.putObject("deep");
        deep.putObject("one")
                .putObject("two")
                .put("three", "3")
                .putArray("four")
                .add("x")
                .add(JsonNodeFactory.instance.nullNode());
        root.putPOJO("files", List.copyOf(List.of("a.csv", "a.geojson")));
        root.putPOJO("three files", List.copyOf(List.of("a.csv", "a.geojson", "b.csv")));
        root.putPOJO("one file", List.of("a.csv"));
        root.putPOJO("no files", List.of());
        root.putPOJO("others", new ArrayList<>(List.of("c.csv", "d \"e\".csv")));
        root.putPOJO("no others", new ArrayList<String>());
        assertThat(PrettyJson.bytes(root)).isNotNull();
        assertThat(ours(root)).isEqualTo(jackson(root));
        assertThat(ours(JsonNodeFactory.instance.objectNode()))
                .isEqualTo(jackson(JsonNodeFactory.instance.objectNode()));
    }

    @Test
    void anObjectWrittenAheadAndClosedWithItsLastFieldsIsTheWholeTreesBytes() throws Exception {
        ObjectNode root = JsonNodeFactory.instance.objectNode();
        root.put("text", "plain \u00e9").put("int", 3).put("double", 0.1).putNull("null");
        root.putArray("ranges").addArray().add(1).add(2);
        root.putObject("nested").put("b", true).putArray("empty");
        for (List<List<String>> lists : List.of(
                List.of(List.<String>of(), List.<String>of()),
                List.of(List.of("8001-1.csv", "8001-1.geojson"), List.of("8002-1.csv")))) {
            PrettyJson.Head head = PrettyJson.head(root.deepCopy());
            ObjectNode tail = JsonNodeFactory.instance.objectNode();
            tail.putPOJO("files", lists.get(0));
            tail.putPOJO("other_files", lists.get(1));
            byte[] closed = head.close(tail);
            ObjectNode whole = root.deepCopy();
            whole.putPOJO("files", lists.get(0));
            whole.putPOJO("other_files", lists.get(1));
            assertThat(closed).isEqualTo(jackson(whole)).isEqualTo(PrettyJson.bytes(whole));
        }
        PrettyJson.Head empty = PrettyJson.head(JsonNodeFactory.instance.objectNode());
        assertThat(empty.close(JsonNodeFactory.instance.objectNode()))
                .isEqualTo(jackson(JsonNodeFactory.instance.objectNode()));
        // a head or a tail it does not know: null, the caller writes the whole tree through the mapper
        assertThat(PrettyJson.head(JsonNodeFactory.instance.objectNode().put("float", 1.1f)))
                .isNull();
        assertThat(PrettyJson.head(root.deepCopy())
                        .close(JsonNodeFactory.instance.objectNode().putPOJO("not strings", List.of(1))))
                .isNull();
    }

    @Test
    void aTreeItDoesNotKnowIsLeftToJackson() throws Exception {
        List<ObjectNode> others = new ArrayList<>();
        others.add(JsonNodeFactory.instance.objectNode().put("float", 1.1f));
        others.add(JsonNodeFactory.instance.objectNode().put("decimal", new java.math.BigDecimal("1.10")));
        others.add(JsonNodeFactory.instance.objectNode().put("binary", new byte[] {1, 2, 3}));
        others.add(JsonNodeFactory.instance.objectNode().putPOJO("not strings", List.of(1, 2)));
        others.add(JsonNodeFactory.instance.objectNode().putPOJO("a record", new Pair(1, "b")));
        for (ObjectNode n : others) {
            assertThat(PrettyJson.bytes(n)).as(n.toString()).isNull();
            assertThat(ours(n)).as(n.toString()).isEqualTo(jackson(n));
        }
    }

    @Test
    void processWritesTheSummaryJacksonWouldHaveWritten() throws Exception {
        Path cap = SimulatedLap.write(dir, 5).capture();
        for (List<String> extra : List.of(List.<String>of(), List.of("--close-loop"))) {
            Path out = dir.resolve("out" + extra.size());
            List<String> args = new ArrayList<>(List.of("process", cap.toString()));
            args.addAll(extra);
            args.addAll(List.of("--out", out.toString()));
            int code = Main.execute(
                    args.toArray(String[]::new),
                    new PrintWriter(new StringWriter(), true),
                    new PrintWriter(new StringWriter(), true),
                    null);
            assertThat(code).isZero();
            byte[] written = Files.readAllBytes(out.resolve("summary.json"));
            // the parsed tree holds the same values (a double's shortest text reads back to that double)
            assertThat(written).isEqualTo(jackson(JACKSON.readTree(written)));
        }
    }
}
