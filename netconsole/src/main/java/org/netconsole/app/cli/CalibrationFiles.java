package org.netconsole.app.cli;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Path;
import org.netconsole.core.heading.CompassCalibration;
import org.netconsole.link.cli.Cli;

/** The compass calibration JSON that calibrate-compass writes and --calibration FILE reads. */
public final class CalibrationFiles {
    private CalibrationFiles() {}

    /** Made when a file is read: process's summary writes a calibration without a mapper ({@link PrettyJson} says why). */
    private static final class Reader {
        static final ObjectMapper JSON = new ObjectMapper();
    }

    public static ObjectNode toJson(CompassCalibration c) {
        ObjectNode n = JsonNodeFactory.instance.objectNode();
        n.put("xsf", c.xsf());
        n.put("ysf", c.ysf());
        n.put("xoff", c.xoff());
        n.put("yoff", c.yoff());
        n.put("xy", c.xy());
        n.put("method", c.method());
        n.put("units", "microtesla");
        return n;
    }

    public static CompassCalibration read(Path file) {
        JsonNode n;
        try {
            n = Reader.JSON.readTree(file.toFile());
        } catch (IOException e) {
            throw new Cli.UserException(file + ": not a compass calibration file (" + firstLine(e.getMessage()) + ")");
        }
        if (n == null || !n.isObject()) {
            throw new Cli.UserException(file + ": not a compass calibration file (expected a JSON object)");
        }
        try {
            // "xy" (the cross term of a rotated soft-iron ellipse) is optional: files with the paper's four
            // numbers read as before
            double xy = n.has("xy") ? number(n, "xy", file) : 0;
            return new CompassCalibration(
                    number(n, "xsf", file),
                    number(n, "ysf", file),
                    number(n, "xoff", file),
                    number(n, "yoff", file),
                    "file",
                    xy);
        } catch (IllegalArgumentException e) {
            throw new Cli.UserException(file + ": " + e.getMessage());
        }
    }

    private static double number(JsonNode n, String field, Path file) {
        JsonNode v = n.get(field);
        if (v == null || !v.isNumber()) {
            throw new Cli.UserException(file + ": compass calibration needs a number \"" + field + "\"");
        }
        return v.asDouble();
    }

    static String firstLine(String s) {
        if (s == null) {
            return "unreadable";
        }
        int i = s.indexOf('\n');
        return i < 0 ? s : s.substring(0, i);
    }
}
