package org.netconsole.link.cli.types;

import java.util.Locale;

/** A NavMote address, 0x8000..0x80FF (PROTOCOL.md section 3): "0x8001" or decimal "32769". */
public record NavMoteId(int address) {
    public static final int MIN = 0x8000;
    public static final int MAX = 0x80FF;

    public NavMoteId {
        if (address < MIN || address > MAX) {
            throw new IllegalArgumentException(
                    String.format(Locale.ROOT, "0x%04x is not a NavMote address (0x8000..0x80FF)", address));
        }
    }

    public static NavMoteId parse(String text) {
        String t = text.strip();
        long a;
        try {
            a = Numbers.hexOrDecimal(t);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("'" + t + "' is not a NavMote address (0x8000..0x80FF, e.g. 0x8001)");
        }
        if (a < MIN || a > MAX) {
            // "8001" is how file names write 0x8001: say so rather than read it as decimal 8001
            String hint = t.matches("(?i)80[0-9a-f]{2}") ? "; did you mean 0x" + t + "?" : "";
            throw new IllegalArgumentException(
                    t + " is not a NavMote address (0x8000..0x80FF, decimal 32768..33023" + hint + ")");
        }
        return new NavMoteId((int) a);
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "0x%04x", address);
    }

    public static final class Converter extends ParsingConverter<NavMoteId> {
        @Override
        protected NavMoteId parse(String text) {
            return NavMoteId.parse(text);
        }
    }
}
