package org.netconsole.link.source;

import java.io.IOException;
import java.net.ConnectException;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.net.SocketTimeoutException;
import java.net.UnknownHostException;
import java.time.Clock;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ConcurrentLinkedQueue;
import org.netconsole.core.source.ByteSink;
import org.netconsole.core.wire.Frame;
import org.netconsole.core.wire.FrameDecoder;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.link.sf.SfConnection;
import org.netconsole.link.sf.SfHandshake;
import org.netconsole.link.sf.SfPackets;
import org.netconsole.link.sf.SfPlatform;
import org.netconsole.link.sf.SfProtocolException;
import org.netconsole.link.sf.SfVersion;

/**
 * A TinyOS SerialForwarder ({@code sf@HOST:PORT}), 1.x or 2.x: the version is read from the
 * server's opening bytes (every TinyOS SerialForwarder sends them first).
 *
 * <p><b>One decode path.</b> A SerialForwarder carries bare packets, without the serial framing.
 * This source re-frames each one with {@link FrameEncoder} (protocol byte "packet, no ack" of the
 * version's dialect, CRC, escapes, flags) and delivers those bytes, so its consumers run the same
 * {@link FrameDecoder}, counters and recorder as for a serial port, and a capture recorded from it
 * replays like a serial capture. The bytes are not checked on the way: a packet the decoder cannot
 * read is counted there as malformed.
 *
 * <p><b>Writes.</b> {@link #write} takes serial-framed bytes, as for a serial port; every packet
 * frame in them is sent as an SF packet (converted to the forwarder's dialect). The link-level ack
 * with the mote is the forwarder's job (TinyOS's SerialForwarder sends packet-with-ack to the mote
 * itself and reports nothing back), so for a packet-with-ack frame this source delivers the ack as
 * soon as the packet is on the socket, which stops an {@code AckingSender} from resending it through
 * the forwarder. End-to-end confirmation comes from the application (CONTROL_ACK).
 *
 * <p><b>Reconnect.</b> {@link #start} connects once so an unreachable forwarder is a clear error;
 * afterwards a lost connection is retried with backoff (RECONNECTING, then CONNECTED), by the
 * reader loop shared with the serial port ({@link ReconnectingSource}). A connection that stays
 * silent longer than the traffic seen so far makes likely ({@link SilencePolicy}) is taken for lost
 * too: an upstream that died without closing the socket would otherwise look CONNECTED for hours.
 *
 * <p>Threads: the sink is called on the reader thread ("sf-reader HOST:PORT") only, acks included;
 * {@link #write} may be called from any thread.
 */
public final class SfClientSource extends ReconnectingSource<SfConnection> {
    /** How long the server may take to send its handshake. */
    public static final Duration HANDSHAKE_TIMEOUT = Duration.ofSeconds(5);
    // The reader wakes this often to deliver synthesized acks and notice close().
    private static final Duration POLL = Duration.ofMillis(50);

    private final String host;
    private final int port;
    private final ConcurrentLinkedQueue<byte[]> acks = new ConcurrentLinkedQueue<>();
    private final Object writeLock = new Object();
    private final SilencePolicy silence;
    // Reader thread only: the gaps between packets, the last packet, reconnects for silence.
    private final long[] gaps = new long[64];
    private int gapCount;
    private long lastPacketNanos = System.nanoTime();
    private int silentReconnects;

    public SfClientSource(String host, int port) {
        this(host, port, ReconnectPolicy.DEFAULT, Clock.systemUTC());
    }

    public SfClientSource(String host, int port, ReconnectPolicy reconnect, Clock clock) {
        this(host, port, reconnect, clock, SilencePolicy.DEFAULT);
    }

    public SfClientSource(String host, int port, ReconnectPolicy reconnect, Clock clock, SilencePolicy silence) {
        super("sf-reader " + host + ":" + port, reconnect, clock);
        this.host = host;
        this.port = port;
        this.silence = silence;
    }

    @Override
    public String describe() {
        return "sf@" + (host.contains(":") ? "[" + host + "]" : host) + ":" + port;
    }

    /** The protocol of the current connection, or null while disconnected. */
    public SfVersion version() {
        SfConnection c = link();
        return c == null ? null : c.version();
    }

    @Override
    public void write(byte[] data) throws IOException {
        List<Frame> frames = new ArrayList<>();
        FrameDecoder d = new FrameDecoder(frames::add);
        d.feed(data, 0, data.length, 0);
        synchronized (writeLock) {
            SfConnection c = link();
            if (c == null) {
                throw new IOException(describe() + ": not connected (reconnecting)");
            }
            for (Frame f : frames) {
                if (!f.hasPacket()) {
                    continue; // acks are between the forwarder and the mote
                }
                byte[] sf;
                try {
                    sf = SfPackets.toSf(f.packet().inDialect(c.version().dialect(), 0));
                } catch (IllegalArgumentException e) {
                    throw new IOException(describe() + ": packet does not fit the "
                            + c.version().label() + " SerialForwarder: " + e.getMessage());
                }
                c.writePacket(sf, true);
                if (f.kind() == Frame.Kind.PACKET_ACK) {
                    acks.add(FrameEncoder.encodeAck(f.dialect(), f.token()));
                }
            }
        }
    }

    @Override
    protected String readOnce(SfConnection c, ByteSink sink) {
        try {
            byte[] sf = c.readPacket();
            deliverAcks(sink);
            long now = System.nanoTime();
            if (sf == null) {
                return silent(now);
            }
            gaps[gapCount++ % gaps.length] = now - lastPacketNanos;
            lastPacketNanos = now;
            silentReconnects = 0;
            if (sf.length > 0) {
                byte[] frame = SfPackets.toFrame(c.version(), sf);
                sink.onBytes(frame, 0, frame.length, nowMicros());
            }
            return null;
        } catch (IOException e) {
            return "connection lost (" + e.getMessage() + ")";
        }
    }

    // Null while the silence is within what the traffic so far makes likely, else why the link is lost.
    private String silent(long now) {
        long longest = 0;
        for (int i = 0, n = Math.min(gapCount, gaps.length); i < n; i++) {
            longest = Math.max(longest, gaps[i]);
        }
        long limit = silence.limitNanos(longest, gapCount, silentReconnects);
        long quiet = now - lastPacketNanos;
        if (quiet <= limit) {
            return null;
        }
        silentReconnects++;
        lastPacketNanos = now; // the next connection gets its own time
        return String.format(
                java.util.Locale.ROOT,
                "upstream silent: no packet for %.1f s (%s)",
                quiet / 1e9,
                gapCount < silence.learnAfter()
                        ? "too little traffic yet to know its pace"
                        : String.format(java.util.Locale.ROOT, "the longest recent gap was %.1f s", longest / 1e9));
    }

    private void deliverAcks(ByteSink sink) {
        for (byte[] a; (a = acks.poll()) != null; ) {
            sink.onBytes(a, 0, a.length, nowMicros());
        }
    }

    @Override
    protected void linkLost() {
        acks.clear();
    }

    @Override
    protected void closeLink(SfConnection c) {
        c.close();
    }

    @Override
    protected SfConnection open() throws IOException {
        Socket s = new Socket();
        try {
            s.connect(new InetSocketAddress(host, port), (int) HANDSHAKE_TIMEOUT.toMillis());
        } catch (UnknownHostException e) {
            s.close();
            throw new IOException(describe() + ": unknown host " + host);
        } catch (ConnectException e) {
            s.close();
            throw new IOException(describe() + ": connection refused (is the SerialForwarder running?)");
        } catch (SocketTimeoutException e) {
            s.close();
            throw new IOException(describe() + ": no answer from " + host + ":" + port + " within "
                    + HANDSHAKE_TIMEOUT.toSeconds() + " s");
        } catch (IOException e) {
            s.close();
            throw new IOException(describe() + ": " + e.getMessage());
        }
        try {
            SfConnection c = SfConnection.connect(s, SfPlatform.MICA2, HANDSHAKE_TIMEOUT);
            c.setReadTimeout(POLL);
            return c;
        } catch (SfProtocolException e) {
            throw new IOException(describe() + ": " + e.getMessage());
        }
    }

    @Override
    protected String connectedMessage(SfConnection c) {
        return connectionMessage(c, false);
    }

    @Override
    protected String reconnectedMessage(SfConnection c, long downMillis) {
        return connectionMessage(c, true);
    }

    // Reader thread, at each (re)connect.
    private String connectionMessage(SfConnection c, boolean again) {
        lastPacketNanos = System.nanoTime();
        SfHandshake.Negotiated n = c.negotiated();
        StringBuilder b = new StringBuilder(describe())
                .append(again ? ": reconnected, " : ": connected, ")
                .append(n.version().label())
                .append(" SerialForwarder");
        if (n.version() == SfVersion.V1 && n.subVersion() == SfHandshake.V1_PLATFORM_VERSION) {
            b.append(", platform ").append(SfPlatform.name(n.peerPlatform()));
            if (!SfPlatform.hasMica2Layout(n.peerPlatform())) {
                b.append(" (warning: not the mica2 TOS_Msg layout of PROTOCOL.md; packets may not decode)");
            }
        }
        if (again && silentReconnects > 0) {
            b.append(" after the upstream went silent (")
                    .append(silentReconnects)
                    .append(silentReconnects == 1 ? " time; " : " times in a row; ")
                    .append("the next wait is longer)");
        }
        return b.toString();
    }
}
