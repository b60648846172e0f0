package org.netconsole.app.gateway;

import java.util.List;
import org.netconsole.core.source.SourceStatus;
import org.netconsole.core.wire.DecoderCounters;
import org.netconsole.link.sf.SfVersion;

/**
 * A gateway's state at one moment, immutable, for the CLI's status line and the GUI's panel.
 *
 * @param serial          the serial link's last status (null before the first)
 * @param decoder         what the frame decoder has seen on the serial stream
 * @param packetsIn       good-CRC packet frames from the serial link: packets, and frames that are not
 *                        packets of PROTOCOL.md but are forwarded as a SerialForwarder does
 * @param forwarded       packets handed to client sockets, all clients, since start
 * @param dropped         packets dropped because a client's queue was full, all clients, since start
 * @param untranslatable  frames the clients of one version could not be given: no form in their
 *                        dialect (a 2.x payload over 29 bytes, a 2.x dispatch other than AM for 1.x
 *                        clients), or no bytes to send; counted once per frame and version
 * @param linkAcks        link-level acks written to the motes for their packet-with-ack frames
 * @param fromClients     packets clients sent
 * @param writesRefused   client packets not written: read-only gateway, bad packet or write queue full
 * @param writesAcked     client packets written to the serial port and acknowledged by the mote
 * @param writesFailed    client packets written but never acknowledged, or not writable
 * @param refused         connections refused: wrong version, no handshake, too many clients
 * @param clients         clients connected now
 */
public record GatewayStatus(
        SourceStatus serial,
        DecoderCounters decoder,
        long packetsIn,
        long forwarded,
        long dropped,
        long untranslatable,
        long linkAcks,
        long fromClients,
        long writesRefused,
        long writesAcked,
        long writesFailed,
        long refused,
        List<Client> clients) {

    /**
     * One connected client.
     *
     * @param id         number in connection order, as the log names it ("client #3")
     * @param peer       its address and port
     * @param version    the SerialForwarder version it speaks
     * @param sinceMicros when it connected (wall clock, microseconds since the epoch)
     * @param sent       packets written to its socket
     * @param dropped    packets dropped for it (queue full)
     * @param queued     packets waiting in its queue now
     * @param received   packets it sent
     */
    public record Client(
            long id,
            String peer,
            SfVersion version,
            long sinceMicros,
            long sent,
            long dropped,
            int queued,
            long received) {}

    public GatewayStatus {
        clients = List.copyOf(clients);
    }

    /**
     * One line: "serial CONNECTED | 2 clients | 1234 packets in | 2468 forwarded | 0 dropped | 0
     * untranslatable | 0 CRC errors", then client writes and refused connections when there are any.
     */
    public String line() {
        return "serial " + (serial == null ? "?" : serial.state()) + " | " + clients.size() + " client"
                + (clients.size() == 1 ? "" : "s") + " | " + packetsIn + " packets in | "
                + forwarded + " forwarded | " + dropped + " dropped | " + untranslatable + " untranslatable | "
                + decoder.crcErrors() + " CRC errors"
                + (fromClients > 0
                        ? " | client writes: " + writesAcked + " acked, " + writesFailed + " failed, " + writesRefused
                                + " refused"
                        : "")
                + (refused > 0 ? " | " + refused + " connections refused" : "");
    }
}
