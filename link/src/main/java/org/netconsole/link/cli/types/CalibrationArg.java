package org.netconsole.link.cli.types;

import java.nio.file.Path;

/**
 * "auto|none|FILE" (--calibration): the compass calibration from the session's calibration walk,
 * none, or a calibrate-compass JSON file (checked readable when parsed).
 *
 * @param file the file for {@link Mode#FILE}, null otherwise
 */
public record CalibrationArg(Mode mode, Path file) {
    public static final CalibrationArg AUTO = new CalibrationArg(Mode.AUTO, null);
    public static final CalibrationArg NONE = new CalibrationArg(Mode.NONE, null);

    public enum Mode {
        AUTO,
        NONE,
        FILE
    }

    public CalibrationArg {
        if ((mode == Mode.FILE) != (file != null)) {
            throw new IllegalArgumentException("a file goes with FILE mode only");
        }
    }

    public static CalibrationArg parse(String text) {
        String t = text.strip();
        if (t.equalsIgnoreCase("auto")) {
            return AUTO;
        }
        if (t.equalsIgnoreCase("none")) {
            return NONE;
        }
        if (t.isEmpty()) {
            throw new IllegalArgumentException("expected auto, none or a calibration file");
        }
        return new CalibrationArg(Mode.FILE, InputFile.check(Path.of(t)));
    }

    @Override
    public String toString() {
        return mode == Mode.FILE ? file.toString() : mode.name().toLowerCase(java.util.Locale.ROOT);
    }

    public static final class Converter extends ParsingConverter<CalibrationArg> {
        @Override
        protected CalibrationArg parse(String text) {
            return CalibrationArg.parse(text);
        }
    }
}
