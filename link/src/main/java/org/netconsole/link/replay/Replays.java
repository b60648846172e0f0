package org.netconsole.link.replay;

import java.io.IOException;
import java.nio.file.Path;
import org.netconsole.link.cli.types.Plural;
import org.netconsole.link.dump.PacketInput;

/** Opens a recorded file for replay, whichever of the two formats it is. */
public final class Replays {
    private Replays() {}

    /**
     * A timeline for {@code file}: a JSON Lines dump keeps its recorded times, a raw capture is
     * timed by {@code baud} (8N1). Throws {@link PacketInput.InputException} with a one-line reason.
     */
    public static Timeline open(Path file, int baud) throws IOException {
        if (java.nio.file.Files.isDirectory(file)) {
            throw new PacketInput.InputException(file + ": is a directory");
        }
        if (!java.nio.file.Files.isReadable(file)) {
            throw new PacketInput.InputException(file + ": no such file or not readable");
        }
        if (java.nio.file.Files.size(file) == 0) {
            throw new PacketInput.InputException(file + ": empty file");
        }
        if (PacketInput.detect(file) == PacketInput.Format.JSONL) {
            DumpTimeline d = DumpTimeline.read(file, baud);
            if (d.size() == 0) {
                throw notACapture(file, "no valid packet in " + Plural.of(java.nio.file.Files.size(file), "byte"));
            }
            return d;
        }
        CaptureTimeline c = CaptureTimeline.read(file, baud);
        if (c.frames() == 0) {
            throw notACapture(file, "no valid frame in " + Plural.of(c.bytes(), "byte"));
        }
        return c;
    }

    /** The CLI's words for a file that is neither (decode, process): one line naming it and why. */
    static PacketInput.InputException notACapture(Path file, String why) {
        return new PacketInput.InputException(file + ": not a RelayMote capture or a NetConsole dump (" + why + ")");
    }
}
