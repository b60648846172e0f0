package org.netconsole.link.sf;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.util.HexFormat;
import org.junit.jupiter.api.Test;

/** The handshake bytes, checked against TinyOS's SFProtocol (1.x and 2.x). */
class SfHandshakeTest {
    private static final HexFormat HEX = HexFormat.ofDelimiter(" ");

    private static byte[] hex(String s) {
        return HEX.parseHex(s);
    }

    @Test
    void v1ServerWithPlatformExchange() throws IOException {
        // Client: 'T' '!' then platform 2 (telos) little-endian.
        var in = new ByteArrayInputStream(hex("54 21 02 00 00 00"));
        var out = new ByteArrayOutputStream();
        SfHandshake.Negotiated n = SfHandshake.serve(SfVersion.V1, SfPlatform.MICA2, in, out);
        assertThat(HEX.formatHex(out.toByteArray())).isEqualTo("54 21 01 00 00 00");
        assertThat(n).isEqualTo(new SfHandshake.Negotiated(SfVersion.V1, '!', SfPlatform.TELOS));
    }

    @Test
    void v1ServerWithOldClientSkipsPlatform() throws IOException {
        // An initial-version (' ') client: the lower version wins, so no platform bytes follow.
        var in = new ByteArrayInputStream(hex("54 20"));
        var out = new ByteArrayOutputStream();
        SfHandshake.Negotiated n = SfHandshake.serve(SfVersion.V1, SfPlatform.MICA2, in, out);
        assertThat(HEX.formatHex(out.toByteArray())).isEqualTo("54 21");
        assertThat(n.subVersion()).isEqualTo(' ');
        assertThat(n.peerPlatform()).isEqualTo(SfPlatform.UNKNOWN);
    }

    @Test
    void v1ServerWithNewerClientUsesItsOwnVersion() throws IOException {
        var in = new ByteArrayInputStream(hex("54 22 01 00 00 00"));
        var out = new ByteArrayOutputStream();
        SfHandshake.Negotiated n = SfHandshake.serve(SfVersion.V1, SfPlatform.MICA2, in, out);
        assertThat(n.subVersion()).isEqualTo('!');
        assertThat(HEX.formatHex(out.toByteArray())).isEqualTo("54 21 01 00 00 00");
    }

    @Test
    void v2ServerHasNoPlatformExchange() throws IOException {
        var in = new ByteArrayInputStream(hex("55 20 AA"));
        var out = new ByteArrayOutputStream();
        SfHandshake.Negotiated n = SfHandshake.serve(SfVersion.V2, SfPlatform.MICA2, in, out);
        assertThat(HEX.formatHex(out.toByteArray())).isEqualTo("55 20");
        assertThat(n).isEqualTo(new SfHandshake.Negotiated(SfVersion.V2, ' ', SfPlatform.UNKNOWN));
        assertThat(in.read())
                .as("the byte after the handshake is left for the packet reader")
                .isEqualTo(0xAA);
    }

    @Test
    void wrongVersionIsNamed() {
        var out = new ByteArrayOutputStream();
        assertThatThrownBy(() -> SfHandshake.serve(SfVersion.V1, 1, new ByteArrayInputStream(hex("55 20")), out))
                .isInstanceOfSatisfying(SfProtocolException.class, e -> {
                    assertThat(e.kind()).isEqualTo(SfProtocolException.Kind.WRONG_VERSION);
                    assertThat(e.peerVersion()).isEqualTo(SfVersion.V2);
                    assertThat(e.getMessage()).contains("TinyOS 2.x", "TinyOS 1.x port");
                });
        assertThatThrownBy(() -> SfHandshake.serve(SfVersion.V2, 1, new ByteArrayInputStream(hex("54 21")), out))
                .isInstanceOfSatisfying(
                        SfProtocolException.class,
                        e -> assertThat(e.peerVersion()).isEqualTo(SfVersion.V1));
    }

    @Test
    void foreignBytesAndSilenceAreNotHandshakes() {
        var out = new ByteArrayOutputStream();
        assertThatThrownBy(() -> SfHandshake.serve(SfVersion.V2, 1, new ByteArrayInputStream("GET /".getBytes()), out))
                .isInstanceOfSatisfying(SfProtocolException.class, e -> {
                    assertThat(e.kind()).isEqualTo(SfProtocolException.Kind.NOT_SF);
                    assertThat(e.getMessage()).contains("0x47 0x45");
                });
        assertThatThrownBy(() -> SfHandshake.serve(SfVersion.V2, 1, new ByteArrayInputStream(hex("55")), out))
                .isInstanceOfSatisfying(
                        SfProtocolException.class,
                        e -> assertThat(e.kind()).isEqualTo(SfProtocolException.Kind.NO_HANDSHAKE));
        assertThatThrownBy(() -> SfHandshake.serve(SfVersion.V1, 1, new ByteArrayInputStream(hex("54 1F")), out))
                .isInstanceOfSatisfying(
                        SfProtocolException.class,
                        e -> assertThat(e.kind()).isEqualTo(SfProtocolException.Kind.NOT_SF));
    }

    @Test
    void clientDetectsV1AndAnswersWithPlatform() throws IOException {
        var in = new ByteArrayInputStream(hex("54 21 03 00 00 00"));
        var out = new ByteArrayOutputStream();
        SfHandshake.Negotiated n = SfHandshake.connect(SfPlatform.MICA2, in, out);
        assertThat(HEX.formatHex(out.toByteArray())).isEqualTo("54 21 01 00 00 00");
        assertThat(n).isEqualTo(new SfHandshake.Negotiated(SfVersion.V1, '!', SfPlatform.MICAZ));
    }

    @Test
    void clientDetectsOldV1Server() throws IOException {
        var out = new ByteArrayOutputStream();
        SfHandshake.Negotiated n = SfHandshake.connect(SfPlatform.MICA2, new ByteArrayInputStream(hex("54 20")), out);
        assertThat(HEX.formatHex(out.toByteArray())).isEqualTo("54 21");
        assertThat(n.subVersion()).isEqualTo(' ');
    }

    @Test
    void clientDetectsV2() throws IOException {
        var out = new ByteArrayOutputStream();
        SfHandshake.Negotiated n = SfHandshake.connect(SfPlatform.MICA2, new ByteArrayInputStream(hex("55 20")), out);
        assertThat(HEX.formatHex(out.toByteArray())).isEqualTo("55 20");
        assertThat(n.version()).isEqualTo(SfVersion.V2);
    }

    @Test
    void defaultPortsAreTinyOs() {
        assertThat(SfVersion.V1.defaultPort()).isEqualTo(9001);
        assertThat(SfVersion.V2.defaultPort()).isEqualTo(9002);
    }
}
