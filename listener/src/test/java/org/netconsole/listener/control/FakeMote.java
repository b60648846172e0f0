package org.netconsole.listener.control;

import static org.awaitility.Awaitility.await;

import java.io.FileInputStream;
import java.io.FileOutputStream;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import java.util.function.Function;
import org.netconsole.core.msg.Message;
import org.netconsole.core.msg.MessageCodec;
import org.netconsole.core.wire.Dialect;
import org.netconsole.core.wire.Frame;
import org.netconsole.core.wire.FrameDecoder;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.core.wire.FrameListener;
import org.netconsole.core.wire.Packet;

/**
 * The far end of a socat pty pair playing the sniffer's base station and the motes behind it:
 * link-acks every packet-with-ack frame (optionally not the first few, to exercise the retries)
 * and answers each CONTROL with the CONTROL_ACKs {@code answer} returns.
 */
public final class FakeMote implements AutoCloseable {
    private final Process socat;
    final Path pcSide;
    private final FileOutputStream out;
    private final Thread reader;
    public final List<Message.Control> received = new CopyOnWriteArrayList<>();
    volatile int linkAcksToDrop;
    public volatile Function<Message.Control, List<Message.ControlAck>> answer =
            c -> List.of(new Message.ControlAck(c.target(), c.seq(), c.command(), Message.ControlAck.OK));

    public FakeMote(Path dir) throws Exception {
        pcSide = dir.resolve("ttyPC");
        Path moteSide = dir.resolve("ttyMOTE");
        socat = new ProcessBuilder("socat", "pty,raw,echo=0,link=" + pcSide, "pty,raw,echo=0,link=" + moteSide)
                .redirectErrorStream(true)
                .redirectOutput(dir.resolve("socat.log").toFile())
                .start();
        // socat creates the links once both ptys exist; there is no event to wait on.
        await("socat's pty pair")
                .atMost(Duration.ofSeconds(5))
                .pollInterval(Duration.ofMillis(10))
                .until(() -> Files.exists(pcSide) && Files.exists(moteSide));
        FileInputStream in = new FileInputStream(moteSide.toFile());
        out = new FileOutputStream(moteSide.toFile());
        FrameDecoder dec = new FrameDecoder(new FrameListener() {
            @Override
            public void onFrame(Frame f) {
                handle(f);
            }
        });
        reader = new Thread(
                () -> {
                    byte[] buf = new byte[256];
                    try {
                        int n;
                        while ((n = in.read(buf)) > 0) {
                            dec.feed(buf, 0, n, 0);
                        }
                    } catch (IOException e) {
                        // socat went away: the test is over
                    }
                },
                "fake-mote");
        reader.setDaemon(true);
        reader.start();
    }

    private void handle(Frame f) {
        if (f.kind() != Frame.Kind.PACKET_ACK) {
            return;
        }
        if (linkAcksToDrop > 0) {
            linkAcksToDrop--;
            return;
        }
        write(FrameEncoder.encodeAck(f.dialect(), f.token()));
        if (MessageCodec.decode(f.packet()) instanceof Message.Control c) {
            received.add(c);
            for (Message.ControlAck a : answer.apply(c)) {
                write(FrameEncoder.encode(
                        Packet.tinyos1(Message.AM_CONTROL_ACK, 0x007E, Dialect.DEFAULT_GROUP, a.encodePayload())));
            }
        }
    }

    private synchronized void write(byte[] frame) {
        try {
            out.write(frame);
            out.flush();
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }

    public String source() {
        return "serial@" + pcSide + ":57600";
    }

    @Override
    public void close() throws Exception {
        socat.destroy();
        socat.waitFor(5, TimeUnit.SECONDS);
        out.close();
    }
}
