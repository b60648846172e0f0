package org.netconsole.app.cli;

import com.fasterxml.jackson.core.JsonEncoding;
import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.util.DefaultPrettyPrinter;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.BooleanNode;
import com.fasterxml.jackson.databind.node.DoubleNode;
import com.fasterxml.jackson.databind.node.IntNode;
import com.fasterxml.jackson.databind.node.LongNode;
import com.fasterxml.jackson.databind.node.NullNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import com.fasterxml.jackson.databind.node.POJONode;
import com.fasterxml.jackson.databind.node.TextNode;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.util.Collection;
import java.util.Map;

/**
 * A tree of plain nodes written through Jackson's streaming generator with its default pretty printer, which is what
 * an {@code ObjectMapper} with {@code INDENT_OUTPUT} drives for the same nodes, so the bytes are the same; but
 * without making an ObjectMapper: the first one loads and links about 170 ms of CPU of Jackson's databind, which
 * {@code process} paid beside its pipeline only to write summary.json (docs/PERFORMANCE.md "Branch speed19"). A node
 * whose writing the mapper's configuration decides (another number type, binary, raw, a POJO other than a collection
 * of strings) makes it answer null: the caller then writes with the mapper itself.
 */
final class PrettyJson {
    /** The generator's factory at Jackson's defaults, the mapper's own (thread-safe once made). */
    private static final JsonFactory FACTORY = new JsonFactory();

    private PrettyJson() {}

    /** {@code root}'s bytes as {@code ObjectMapper.enable(INDENT_OUTPUT).writeValue} writes them; null: not ours. */
    static byte[] bytes(JsonNode root) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream(1 << 12);
        try (JsonGenerator g = FACTORY.createGenerator(out, JsonEncoding.UTF8)) {
            g.setPrettyPrinter(new DefaultPrettyPrinter());
            if (!value(g, root)) {
                return null;
            }
        }
        return out.toByteArray();
    }

    /** {@code root} to {@code out} as the summary's mapper writes it (with it, when the tree is not ours); then closed. */
    static void write(OutputStream out, JsonNode root) throws IOException {
        byte[] b = bytes(root);
        if (b == null) {
            ProcessCommand.Json.MAPPER.writeValue(out, root); // closes the stream, as below
            return;
        }
        out.write(b);
        out.close(); // Jackson's AUTO_CLOSE_TARGET
    }

    /**
     * {@code root}'s fields written ahead as {@link #bytes} writes them, the object left open for fields known only
     * later ({@link Head#close}); null when the tree is not ours.
     */
    static Head head(ObjectNode root) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream(1 << 12);
        JsonGenerator g = FACTORY.createGenerator(out, JsonEncoding.UTF8);
        g.setPrettyPrinter(new DefaultPrettyPrinter());
        g.writeStartObject();
        return fields(g, root) ? new Head(g, out) : null;
    }

    /** An object whose first fields are written: the generator waits, open, on the thread that wrote them. */
    static final class Head {
        private final JsonGenerator g;
        private final ByteArrayOutputStream out;

        private Head(JsonGenerator g, ByteArrayOutputStream out) {
            this.g = g;
            this.out = out;
        }

        /**
         * The whole object's bytes, {@code tail}'s fields after the head's: what {@link #bytes} gives for the head's
         * tree with them put last; null when {@code tail} is not ours.
         */
        byte[] close(ObjectNode tail) throws IOException {
            try (g) {
                if (!fields(g, tail)) {
                    return null;
                }
                g.writeEndObject();
            }
            return out.toByteArray();
        }
    }

    /**
     * {@code root} with {@code tail}'s fields put last, to {@code out} as {@link #write(OutputStream, JsonNode)}
     * writes it: {@code head} ({@code root}'s fields written ahead; null: none) closed with them, or the whole tree
     * when either is not ours.
     */
    static void write(OutputStream out, Head head, ObjectNode root, ObjectNode tail) throws IOException {
        byte[] b = head == null ? null : head.close(tail);
        if (b == null) {
            root.setAll(tail);
            write(out, root);
            return;
        }
        out.write(b);
        out.close(); // Jackson's AUTO_CLOSE_TARGET
    }

    private static boolean fields(JsonGenerator g, ObjectNode o) throws IOException {
        for (Map.Entry<String, JsonNode> e : o.properties()) {
            g.writeFieldName(e.getKey());
            if (!value(g, e.getValue())) {
                return false;
            }
        }
        return true;
    }

    private static boolean value(JsonGenerator g, JsonNode n) throws IOException {
        if (n instanceof ObjectNode o) {
            g.writeStartObject();
            if (!fields(g, o)) {
                return false;
            }
            g.writeEndObject();
        } else if (n instanceof ArrayNode a) {
            g.writeStartArray();
            for (JsonNode e : a) {
                if (!value(g, e)) {
                    return false;
                }
            }
            g.writeEndArray();
        } else if (n instanceof TextNode t) {
            g.writeString(t.textValue());
        } else if (n instanceof DoubleNode d) {
            g.writeNumber(d.doubleValue());
        } else if (n instanceof IntNode i) {
            g.writeNumber(i.intValue());
        } else if (n instanceof LongNode l) {
            g.writeNumber(l.longValue());
        } else if (n instanceof BooleanNode b) {
            g.writeBoolean(b.booleanValue());
        } else if (n instanceof NullNode) {
            g.writeNull();
        } else if (n instanceof POJONode p && p.getPojo() instanceof Collection<?> c) {
            // the file lists: a collection of strings is an array of them, as the mapper's collection serializer writes
            // it
            g.writeStartArray();
            for (Object e : c) {
                if (!(e instanceof String s)) {
                    return false;
                }
                g.writeString(s);
            }
            g.writeEndArray();
        } else {
            return false;
        }
        return true;
    }
}
