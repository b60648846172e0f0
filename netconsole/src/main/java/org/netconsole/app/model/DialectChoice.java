package org.netconsole.app.model;

import org.netconsole.core.wire.Dialect;

/** Which framing the operator expects: both (auto, the default) or only one. */
public enum DialectChoice {
    AUTO("auto"),
    TINYOS1("TinyOS 1.x"),
    TINYOS2("TinyOS 2.x");

    private final String label;

    DialectChoice(String label) {
        this.label = label;
    }

    /** Whether packets of {@code d} are taken; the others are counted as foreign. */
    public boolean accepts(Dialect d) {
        return this == AUTO || (this == TINYOS1 ? d == Dialect.TINYOS1 : d == Dialect.TINYOS2);
    }

    /** The dialect for commands the PC sends: TinyOS 1.x unless 2.x is chosen (PROTOCOL.md section 2). */
    public Dialect sendDialect() {
        return this == TINYOS2 ? Dialect.TINYOS2 : Dialect.TINYOS1;
    }

    @Override
    public String toString() {
        return label;
    }
}
