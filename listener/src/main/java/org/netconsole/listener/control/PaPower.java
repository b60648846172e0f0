package org.netconsole.listener.control;

import java.util.List;
import java.util.Optional;

/**
 * CC1000 PA_POW register values with their output power at 433 MHz, for the RF power control.
 *
 * <p>The anchors 0x0F = 0 dBm and 0xFF = +5 dBm are fixed by PROTOCOL.md section 4. The steps from
 * -20 dBm to 0 dBm are the CC1000 datasheet's (SWRS048) 433 MHz output-power column. The datasheet
 * programs up to +10 dBm at 433 MHz, but PROTOCOL.md (normative for this project) names 0xFF as
 * +5 dBm, so no intermediate positive settings are offered: their labels could not be made
 * consistent with both. Any other register value can still be sent raw ({@code --pa 0xNN}) and is
 * shown without a dBm label.
 */
public final class PaPower {
    private PaPower() {}

    /** One register value and its output power. */
    public record Setting(int paPow, int dBm) {
        public String label() {
            return String.format("%+d dBm (PA_POW 0x%02X)", dBm, paPow);
        }

        @Override
        public String toString() {
            return label();
        }
    }

    /** Ascending output power. */
    public static final List<Setting> AT_433_MHZ = List.of(
            new Setting(0x01, -20),
            new Setting(0x02, -18),
            new Setting(0x03, -15),
            new Setting(0x04, -12),
            new Setting(0x05, -10),
            new Setting(0x06, -8),
            new Setting(0x07, -7),
            new Setting(0x08, -6),
            new Setting(0x09, -5),
            new Setting(0x0A, -4),
            new Setting(0x0B, -3),
            new Setting(0x0C, -2),
            new Setting(0x0E, -1),
            new Setting(0x0F, 0),
            new Setting(0xFF, 5));

    public static Optional<Setting> forDbm(int dBm) {
        return AT_433_MHZ.stream().filter(s -> s.dBm() == dBm).findFirst();
    }

    public static Optional<Setting> forRegister(int paPow) {
        return AT_433_MHZ.stream().filter(s -> s.paPow() == paPow).findFirst();
    }

    /** "0 dBm" for a known register value, else "PA_POW 0x40". */
    public static String describe(int paPow) {
        if (paPow < 0) {
            return "unknown";
        }
        return forRegister(paPow)
                .map(s -> String.format("%+d dBm", s.dBm()))
                .orElse(String.format("PA_POW 0x%02X", paPow));
    }

    public static String dbmChoices() {
        return AT_433_MHZ.stream()
                .map(s -> Integer.toString(s.dBm()))
                .reduce((a, b) -> a + ", " + b)
                .orElse("");
    }
}
