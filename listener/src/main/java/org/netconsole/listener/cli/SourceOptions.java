package org.netconsole.listener.cli;

import java.io.IOException;
import org.netconsole.core.source.ByteSource;
import org.netconsole.core.wire.Dialect;
import org.netconsole.link.cli.Cli;
import org.netconsole.link.cli.LinkOptions;
import org.netconsole.link.replay.ReplaySource;
import org.netconsole.link.replay.Replays;
import org.netconsole.link.source.SourceSpec;
import org.netconsole.link.source.Sources;
import org.netconsole.listener.ListenerLink;
import picocli.CommandLine.Mixin;

/** The source options every live command shares (same spec strings as NetConsole). */
public final class SourceOptions {
    @Mixin
    LinkOptions.Source source;

    @Mixin
    LinkOptions.DialectOption dialect;

    Dialect dialect() {
        return dialect.dialect();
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
            return Sources.withReplay(
                            p -> new ReplaySource(Replays.open(p, SourceSpec.DEFAULT_BAUD), ReplaySource.FULL_SPEED))
                    .open(source.spec());
        } catch (IllegalArgumentException | IOException e) {
            throw new Cli.UserException(e.getMessage());
        }
    }
}
