package org.netconsole.listener.cli;

import java.io.IOException;
import org.netconsole.link.cli.Cli;
import org.netconsole.link.cli.types.Choices;
import org.netconsole.link.cli.types.SourceArg;
import org.netconsole.link.source.SourceSpec;
import org.netconsole.link.source.Sources;
import org.netconsole.link.replay.ReplaySource;
import org.netconsole.link.replay.Replays;
import org.netconsole.core.source.ByteSource;
import org.netconsole.core.wire.Dialect;
import org.netconsole.listener.ListenerLink;
import picocli.CommandLine.Option;

/** The source options every live command shares (same spec strings as NetConsole). */
public final class SourceOptions {
    @Option(names = "--source", required = true, paramLabel = "SPEC", converter = SourceArg.Converter.class,
            description = "serial@PORT[:BAUD] (57600 default), sf@HOST[:PORT], or a capture file to replay")
    SourceSpec source;

    @Option(names = "--dialect", defaultValue = "tinyos1", paramLabel = "tinyos1|tinyos2",
            converter = Choices.DialectConverter.class,
            description = "dialect of the frames we send (both are decoded); default ${DEFAULT-VALUE}")
    Dialect dialect;

    Dialect dialect() {
        return dialect;
    }

    /**
     * Starts {@code link}; a source that cannot start (a missing or busy port, no SerialForwarder there)
     * is one line for the user and exit 1, as in the gateway, with the link closed.
     */
    static void start(ListenerLink link) {
        try {
            link.start();
        } catch (IOException e) {
            link.close();
            throw new Cli.UserException(e.getMessage(), Cli.EXIT_FINDING);
        }
    }

    /** Opens (not starts) the source; replays run at full speed. */
    ByteSource open() {
        try {
            return Sources.withReplay(p -> new ReplaySource(Replays.open(p, SourceSpec.DEFAULT_BAUD),
                    ReplaySource.FULL_SPEED)).open(source);
        } catch (IllegalArgumentException | IOException e) {
            throw new Cli.UserException(e.getMessage());
        }
    }
}
