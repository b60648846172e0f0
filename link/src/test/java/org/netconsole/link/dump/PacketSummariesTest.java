package org.netconsole.link.dump;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;

/** The packet table's summaries: values scaled to volts, metres and hertz by the layouts' scales and units. */
class PacketSummariesTest {
    private Locale saved;

    @BeforeEach
    void english() {
        saved = Locale.getDefault();
        Locale.setDefault(Locale.ROOT);
    }

    @AfterEach
    void restore() {
        Locale.setDefault(saved);
    }

    @Test
    void scaledValuesAreInTheirUnits() {
        assertThat(PacketSummaries.summary(new Message.NavPing(0x8001, 2, 15, 37)))
                .isEqualTo("NavMote 0x8001 session 2, 15 lines pending, battery 3.7 V");
        assertThat(PacketSummaries.summary(new Message.Telemetry(
                        101, 0xFFFF, 1, 0x0F, 3, 0, -125, 40, 1, List.of(new Message.Neighbour(0x8001, 90)))))
                .isEqualTo("node 101 parent none, 1 hop, RF 0x0F, (-12.5 m, 4.0 m), receiving dump, hears 0x8001 q90");
        assertThat(PacketSummaries.summary(new Message.Control(0x8001, 3, 0, 4, 15, -20)))
                .isEqualTo("to 0x8001: command 0x03 arg 0x00 seq 4 (1.5 m, -2.0 m)");
        assertThat(PacketSummaries.summary(
                        new Message.NavDump(0x8001, 1, 0, new Line.Header(0, 0x8001, 3000, 15, -20, 0))))
                .isEqualTo("NavMote 0x8001 session 1 line 0: header, 30.00 Hz, start (1.5 m, -2.0 m)");
    }
}
