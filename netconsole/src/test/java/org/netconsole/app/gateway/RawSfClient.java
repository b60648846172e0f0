package org.netconsole.app.gateway;

import java.io.IOException;
import java.net.InetAddress;
import java.net.Socket;
import java.time.Duration;
import java.util.List;
import org.netconsole.link.sf.SfConnection;
import org.netconsole.link.sf.SfPlatform;

/** A SerialForwarder client that keeps every packet it reads, as a TinyOS tool would see them. */
final class RawSfClient implements AutoCloseable {
    final SfConnection conn;
    final List<byte[]> packets = java.util.Collections.synchronizedList(new java.util.ArrayList<>());
    final List<Long> arrivalNanos = java.util.Collections.synchronizedList(new java.util.ArrayList<>());
    volatile IOException failure;
    private final Thread reader;

    RawSfClient(int port) throws IOException {
        this(port, 0);
    }

    /** @param receiveBuffer socket receive buffer in bytes, 0 for the system default */
    RawSfClient(int port, int receiveBuffer) throws IOException {
        Socket s = new Socket();
        if (receiveBuffer > 0) {
            s.setReceiveBufferSize(receiveBuffer);
        }
        s.connect(new java.net.InetSocketAddress(InetAddress.getLoopbackAddress(), port));
        conn = SfConnection.connect(s, SfPlatform.MICA2, Duration.ofSeconds(5));
        reader = new Thread(
                () -> {
                    try {
                        while (true) {
                            byte[] p = conn.readPacket();
                            if (p != null) {
                                arrivalNanos.add(System.nanoTime());
                                packets.add(p);
                            }
                        }
                    } catch (IOException e) {
                        failure = e;
                    }
                },
                "test-sf-client");
        reader.setDaemon(true);
        reader.start();
    }

    /** A client that connects and handshakes but never reads. */
    static SfConnection silent(int port, int receiveBuffer) throws IOException {
        Socket s = new Socket();
        s.setReceiveBufferSize(receiveBuffer);
        s.connect(new java.net.InetSocketAddress(InetAddress.getLoopbackAddress(), port));
        return SfConnection.connect(s, SfPlatform.MICA2, Duration.ofSeconds(5));
    }

    @Override
    public void close() throws InterruptedException {
        conn.close();
        reader.join(2000);
    }
}
