package org.netconsole.link.sf;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.EOFException;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.time.Duration;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;

/** Both sides over a real loopback socket. */
class SfConnectionTest {

    @Test
    void packetsBothWaysAfterHandshake() throws Exception {
        try (ServerSocket ss = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            CompletableFuture<SfConnection> server = CompletableFuture.supplyAsync(() -> {
                try {
                    return SfConnection.accept(ss.accept(), SfVersion.V1, SfPlatform.MICA2, Duration.ofSeconds(5));
                } catch (Exception e) {
                    throw new RuntimeException(e);
                }
            });
            try (SfConnection client = SfConnection.connect(
                            new Socket(ss.getInetAddress(), ss.getLocalPort()),
                            SfPlatform.MICA2,
                            Duration.ofSeconds(5));
                    SfConnection srv = server.get(5, TimeUnit.SECONDS)) {
                assertThat(client.version()).isEqualTo(SfVersion.V1);
                assertThat(client.negotiated().peerPlatform()).isEqualTo(SfPlatform.MICA2);
                assertThat(srv.negotiated().peerPlatform()).isEqualTo(SfPlatform.MICA2);
                srv.writePacket(new byte[] {1, 2, 3}, true);
                assertThat(client.readPacket()).containsExactly(1, 2, 3);
                client.writePacket(new byte[255], true);
                assertThat(srv.readPacket()).hasSize(255);
                assertThatThrownBy(() -> client.writePacket(new byte[256], true))
                        .hasMessageContaining("1..255");
                client.close();
                assertThatThrownBy(srv::readPacket).isInstanceOf(EOFException.class);
            }
        }
    }

    @Test
    void partialPacketSurvivesAReadTimeout() throws Exception {
        try (ServerSocket ss = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            CompletableFuture<Socket> raw = CompletableFuture.supplyAsync(() -> {
                try {
                    Socket s = ss.accept();
                    OutputStream o = s.getOutputStream();
                    o.write(new byte[] {'U', ' '});
                    o.write(new byte[] {4, 9, 8}); // half a packet
                    o.flush();
                    return s;
                } catch (Exception e) {
                    throw new RuntimeException(e);
                }
            });
            try (SfConnection client = SfConnection.connect(
                            new Socket(ss.getInetAddress(), ss.getLocalPort()),
                            SfPlatform.MICA2,
                            Duration.ofSeconds(5));
                    Socket server = raw.get(5, TimeUnit.SECONDS)) {
                assertThat(server.getInputStream().readNBytes(2)).containsExactly('U', ' ');
                client.setReadTimeout(Duration.ofMillis(50));
                assertThat(client.readPacket()).isNull();
                server.getOutputStream().write(new byte[] {7, 6, 0});
                server.getOutputStream().flush();
                client.setReadTimeout(Duration.ofSeconds(5));
                assertThat(client.readPacket()).containsExactly(9, 8, 7, 6);
                assertThatThrownBy(client::readPacket)
                        .as("2.x forbids 0-byte packets")
                        .isInstanceOfSatisfying(
                                SfProtocolException.class,
                                e -> assertThat(e.kind()).isEqualTo(SfProtocolException.Kind.BAD_PACKET));
            }
        }
    }
}
