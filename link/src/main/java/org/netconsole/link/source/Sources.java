package org.netconsole.link.source;

import java.io.IOException;
import java.nio.file.Path;
import java.time.Clock;
import org.netconsole.core.source.ByteSource;

/**
 * Opens a byte source from a source string ({@link SourceSpec}), for the GUI, the Listener and the
 * CLI. Capture replay lives in the replay package; pass its opener to {@link #withReplay}.
 * The returned source is not started.
 */
public final class Sources {

    /** Opens a capture or JSON Lines dump for replay. */
    @FunctionalInterface
    public interface ReplayOpener {
        ByteSource open(Path path) throws IOException;
    }

    private final ReplayOpener replay;
    private final ReconnectPolicy reconnect;

    private Sources(ReplayOpener replay, ReconnectPolicy reconnect) {
        this.replay = replay;
        this.reconnect = reconnect;
    }

    /** Live links only (serial, SerialForwarder); a replay spec is refused with a clear message. */
    public static Sources live() {
        return new Sources(null, ReconnectPolicy.DEFAULT);
    }

    public static Sources withReplay(ReplayOpener replay) {
        return new Sources(replay, ReconnectPolicy.DEFAULT);
    }

    public Sources reconnecting(ReconnectPolicy policy) {
        return new Sources(replay, policy);
    }

    /** Parses and opens; a bad string is an IllegalArgumentException with a one-line message. */
    public ByteSource open(String spec) throws IOException {
        return open(SourceSpec.parse(spec));
    }

    public ByteSource open(SourceSpec spec) throws IOException {
        if (spec instanceof SourceSpec.Serial s) {
            return new SerialByteSource(s.port(), s.baud(), reconnect, Clock.systemUTC());
        }
        if (spec instanceof SourceSpec.Sf s) {
            return new SfClientSource(s.host(), s.port(), reconnect, Clock.systemUTC());
        }
        Path path = ((SourceSpec.Replay) spec).path();
        if (replay == null) {
            throw new IOException("'" + path + "' is a capture; this tool needs a live source"
                    + " (serial@PORT[:BAUD] or sf@HOST[:PORT])");
        }
        return replay.open(path);
    }
}
