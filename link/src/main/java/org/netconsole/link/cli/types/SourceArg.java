package org.netconsole.link.cli.types;

import org.netconsole.link.source.SourceSpec;

/** "serial@PORT[:BAUD]", "sf@HOST[:PORT]" or a capture file (--source), read as {@link SourceSpec#parse} does. */
public final class SourceArg {
    private SourceArg() {}

    public static final class Converter extends ParsingConverter<SourceSpec> {
        @Override
        protected SourceSpec parse(String text) {
            return SourceSpec.parse(text);
        }
    }
}
