package org.netconsole.link.sf;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.HexFormat;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.netconsole.core.wire.Frame;
import org.netconsole.core.wire.FrameDecoder;
import org.netconsole.core.wire.Packet;

/** SF packet bytes against the PROTOCOL.md frame examples. */
class SfPacketsTest {
    private static final HexFormat HEX = HexFormat.ofDelimiter(" ").withUpperCase();

    // PROTOCOL.md section 2 examples.
    private static final String V1_FRAME = "7E 42 FF FF 0A 22 02 34 12 72 81 7E";
    private static final String V2_FRAME = "7E 45 00 BE EF 00 00 05 7D 5D 06 01 02 03 04 05 B6 8B 7E";

    @Test
    void v1PacketIsTheTosMsg() {
        Packet p = Packet.tinyos1(0x0A, 0xFFFF, 0x22, new byte[] {0x34, 0x12});
        assertThat(HEX.formatHex(SfPackets.toSf(p))).isEqualTo("FF FF 0A 22 02 34 12");
        assertThat(HEX.formatHex(SfPackets.toFrame(SfVersion.V1, SfPackets.toSf(p))))
                .isEqualTo(V1_FRAME);
        assertThat(SfPackets.parse(SfVersion.V1, SfPackets.toSf(p))).isEqualTo(p);
    }

    @Test
    void v2PacketIsDispatchHeaderPayload() {
        Packet p = Packet.tinyos2(6, 0xBEEF, 0, 0x7D, new byte[] {1, 2, 3, 4, 5});
        assertThat(HEX.formatHex(SfPackets.toSf(p))).isEqualTo("00 BE EF 00 00 05 7D 06 01 02 03 04 05");
        assertThat(HEX.formatHex(SfPackets.toFrame(SfVersion.V2, SfPackets.toSf(p))))
                .isEqualTo(V2_FRAME);
        assertThat(SfPackets.parse(SfVersion.V2, SfPackets.toSf(p))).isEqualTo(p);
    }

    @Test
    void reframedBytesDecodeLikeSerial() {
        List<Frame> frames = new ArrayList<>();
        FrameDecoder d = new FrameDecoder(frames::add);
        d.feed(SfPackets.toFrame(SfVersion.V1, HEX.parseHex("FF FF 0A 22 02 34 12")));
        d.feed(SfPackets.toFrame(SfVersion.V1, HEX.parseHex("FF FF 0A 22 05 34 12"))); // length lies
        assertThat(frames).hasSize(1);
        assertThat(d.counters().malformed()).isEqualTo(1);
    }

    @Test
    void badPacketsAreRefusedWithAReason() {
        assertThatThrownBy(() -> SfPackets.parse(SfVersion.V1, HEX.parseHex("FF FF 0A")))
                .hasMessageContaining("5-byte header");
        assertThatThrownBy(() -> SfPackets.parse(SfVersion.V1, HEX.parseHex("FF FF 0A 22 03 34 12")))
                .hasMessageContaining("length field 3");
        assertThatThrownBy(() -> SfPackets.parse(SfVersion.V2, HEX.parseHex("01 BE EF 00 00 00 7D 06")))
                .hasMessageContaining("dispatch byte 0x1");
    }
}
