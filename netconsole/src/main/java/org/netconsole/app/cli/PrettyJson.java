package org.netconsole.app.cli;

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
import java.io.IOException;
import java.io.OutputStream;
import java.util.Arrays;
import java.util.Collection;
import java.util.Map;
import org.netconsole.core.text.AsciiBytes;

/**
 * A tree of plain nodes in the layout of Jackson's {@code ObjectMapper} with {@code INDENT_OUTPUT} (its default pretty
 * printer: two spaces an object level, {@code "name" : value}, arrays on one line as {@code [ a, b ]}, empty ones
 * {@code { }} and {@code [ ]}; numbers as Jackson writes them, non-finite doubles quoted), byte for byte, without an
 * ObjectMapper: making the first one loads and links about 170 ms of CPU of Jackson's databind, which {@code process}
 * paid on a warm-up thread beside its pipeline only to write summary.json. A node it does not know (another number
 * type, binary, raw, a POJO other than a collection of strings, a string with a lone surrogate) makes it answer null: the caller then
 * writes with Jackson itself.
 */
final class PrettyJson {
    private static final String EOL = System.lineSeparator(); // Jackson's DefaultIndenter: the system's line feed

    private final AsciiBytes out = new AsciiBytes(1 << 12);

    private PrettyJson() {}

    /** {@code root}'s bytes as {@code ObjectMapper.enable(INDENT_OUTPUT).writeValue} writes them; null: not ours. */
    static byte[] bytes(JsonNode root) {
        PrettyJson w = new PrettyJson();
        return w.value(root, 0) ? w.out.toByteArray() : null;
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

    private boolean value(JsonNode n, int depth) {
        if (n instanceof ObjectNode o) {
            return object(o, depth);
        }
        if (n instanceof ArrayNode a) {
            out.append('[');
            if (a.isEmpty()) {
                out.append(' ');
            }
            for (int i = 0; i < a.size(); i++) {
                out.append(i == 0 ? " " : ", ");
                if (!value(a.get(i), depth)) {
                    return false;
                }
            }
            out.append(a.isEmpty() ? "]" : " ]");
            return true;
        }
        if (n instanceof TextNode t) {
            return string(t.textValue());
        }
        if (n instanceof DoubleNode d) {
            return number(d.doubleValue(), Double.toString(d.doubleValue()));
        }
        if (n instanceof IntNode || n instanceof LongNode) {
            out.append(n.longValue());
            return true;
        }
        if (n instanceof BooleanNode b) {
            out.append(b.booleanValue() ? "true" : "false");
            return true;
        }
        if (n instanceof NullNode) {
            out.append("null");
            return true;
        }
        if (n instanceof POJONode p && p.getPojo() instanceof Collection<?> c) {
            // the file lists: a collection of strings is a one-line array, as Jackson's collection serializer writes it
            out.append('[');
            if (c.isEmpty()) {
                out.append(' ');
            }
            boolean first = true;
            for (Object e : c) {
                if (!(e instanceof String s)) {
                    return false;
                }
                out.append(first ? " " : ", ");
                first = false;
                if (!string(s)) {
                    return false;
                }
            }
            out.append(c.isEmpty() ? "]" : " ]");
            return true;
        }
        return false;
    }

    private boolean object(ObjectNode o, int depth) {
        out.append('{');
        if (o.isEmpty()) {
            out.append(" }");
            return true;
        }
        boolean first = true;
        for (Map.Entry<String, JsonNode> e : o.properties()) {
            if (!first) {
                out.append(',');
            }
            first = false;
            indent(depth + 1);
            if (!string(e.getKey())) {
                return false;
            }
            out.append(" : ");
            if (!value(e.getValue(), depth + 1)) {
                return false;
            }
        }
        indent(depth);
        out.append('}');
        return true;
    }

    private void indent(int depth) {
        out.append(EOL);
        for (int i = 0; i < depth; i++) {
            out.append("  ");
        }
    }

    /** A finite number's text as it is; a non-finite one quoted (Jackson's QUOTE_NON_NUMERIC_NUMBERS, on by default). */
    private boolean number(double v, String text) {
        if (Double.isFinite(v)) {
            out.append(text);
            return true;
        }
        return string(text);
    }

    private boolean string(String s) {
        boolean surrogates = false;
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            if (Character.isSurrogate(c)) {
                if (!Character.isHighSurrogate(c)
                        || i + 1 == s.length()
                        || !Character.isLowSurrogate(s.charAt(i + 1))) {
                    return false; // Jackson has its own ways with a lone surrogate
                }
                surrogates = true;
                i++;
            }
        }
        if (!surrogates) {
            out.appendJsonString(s);
            return true;
        }
        // Jackson 2.18+ writes a character beyond the BMP as its two escaped surrogates
        // (COMBINE_UNICODE_SURROGATES_IN_UTF8
        // off by default): the runs between them as any string
        out.append('"');
        int from = 0;
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            if (Character.isSurrogate(c)) {
                appendInner(s.substring(from, i));
                out.append("\\u")
                        .append(HEX.charAt(c >>> 12))
                        .append(HEX.charAt((c >>> 8) & 0xF))
                        .append(HEX.charAt((c >>> 4) & 0xF))
                        .append(HEX.charAt(c & 0xF));
                from = i + 1;
            }
        }
        appendInner(s.substring(from));
        out.append('"');
        return true;
    }

    private static final String HEX = "0123456789ABCDEF";

    /** {@code s} escaped as a JSON string's inside, without its quotes. */
    private void appendInner(String s) {
        byte[] quoted = new AsciiBytes(s.length() + 8).appendJsonString(s).toByteArray();
        out.append(Arrays.copyOfRange(quoted, 1, quoted.length - 1));
    }
}
