package org.netconsole.link.cli;

import org.netconsole.core.wire.Dialect;
import org.netconsole.link.cli.types.Choices;
import org.netconsole.link.cli.types.SourceArg;
import org.netconsole.link.source.SourceSpec;
import picocli.CommandLine.Option;

/**
 * The {@code --source} and {@code --dialect} options of every command of both jars that has them, as picocli
 * mixins ({@code @Mixin LinkOptions.Source source;}): one spelling, one converter, one help text.
 */
public final class LinkOptions {
    static final String SOURCE_HELP =
            "serial@PORT[:BAUD] (57600 default), sf@HOST[:PORT], or a capture / JSON Lines" + " file to replay";

    private LinkOptions() {}

    /** {@code --source SPEC}, required. */
    public static final class Source {
        @Option(
                names = "--source",
                required = true,
                paramLabel = "SPEC",
                converter = SourceArg.Converter.class,
                description = SOURCE_HELP)
        SourceSpec spec;

        public SourceSpec spec() {
            return spec;
        }
    }

    /** {@code --source SPEC}, optional: connect at start; null when not given. */
    public static final class OptionalSource {
        @Option(
                names = "--source",
                paramLabel = "SPEC",
                converter = SourceArg.Converter.class,
                description = SOURCE_HELP + ", opened at start")
        SourceSpec spec;

        public SourceSpec spec() {
            return spec;
        }
    }

    /** {@code --dialect tinyos1|tinyos2}: the framing of what the command writes (both are always decoded). */
    public static final class DialectOption {
        @Option(
                names = "--dialect",
                defaultValue = "tinyos1",
                paramLabel = "tinyos1|tinyos2",
                converter = Choices.DialectConverter.class,
                description = "TinyOS dialect of the frames written (both are decoded); default ${DEFAULT-VALUE}")
        Dialect dialect;

        public Dialect dialect() {
            return dialect;
        }
    }
}
