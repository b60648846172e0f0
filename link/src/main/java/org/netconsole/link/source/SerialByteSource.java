package org.netconsole.link.source;

import com.fazecast.jSerialComm.SerialPort;
import com.fazecast.jSerialComm.SerialPortInvalidPortException;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Clock;
import java.util.stream.Collectors;
import org.netconsole.core.source.ByteSink;

/**
 * A serial port through jSerialComm: any baud, 8N1, no flow control (PROTOCOL.md section 1).
 *
 * <p>{@link #start} opens the port at once, so a missing or busy port is a clear error there. After
 * that the reader thread owns the link: when the port disappears or a read fails (USB unplug) it
 * reports {@code RECONNECTING}, retries with {@link ReconnectPolicy} backoff and reports
 * {@code CONNECTED} again when the port comes back; bytes received meanwhile are simply not there
 * (the loop is {@link ReconnectingSource}, shared with the SerialForwarder client).
 * The port is looked up by name on every attempt, because a re-plugged adapter, or a restarted
 * socat, may put the same name on a different device node (jSerialComm resolves symlinks such as
 * /tmp/ttyV0 to /dev/pts/N when it opens them).
 *
 * <p>Threads: the sink is called on the reader thread ("serial-reader PORT") only. {@link #write}
 * may be called from any thread; it fails while the link is down.
 */
public final class SerialByteSource extends ReconnectingSource<SerialPort> {
    // VTIME has 100 ms resolution: the reader wakes at least this often to notice close().
    private static final int READ_TIMEOUT_MS = 100;
    // A write that cannot drain in this long means nothing is reading the other end.
    private static final int WRITE_TIMEOUT_MS = 2000;
    // Idle reads between checks that the port's device node still exists (about 1 s).
    private static final int IDLE_READS_PER_CHECK = 10;
    // Linux errnos jSerialComm reports from open()/flock().
    private static final int ENOENT = 2;
    private static final int EACCES = 13;
    private static final int EPERM = 1;
    private static final int EAGAIN = 11;
    private static final int EBUSY = 16;

    private final String portName;
    private final int baud;
    private final Object writeLock = new Object();
    private final byte[] buf = new byte[4096]; // reader thread only
    private int idle; // reader thread only: reads in a row that returned nothing

    public SerialByteSource(String portName, int baud) {
        this(portName, baud, ReconnectPolicy.DEFAULT, Clock.systemUTC());
    }

    public SerialByteSource(String portName, int baud, ReconnectPolicy reconnect, Clock clock) {
        super("serial-reader " + portName, reconnect, clock);
        if (baud <= 0) {
            throw new IllegalArgumentException("baud rate must be positive, not " + baud);
        }
        this.portName = portName;
        this.baud = baud;
    }

    @Override
    public String describe() {
        return "serial@" + portName + ":" + baud;
    }

    public String portName() {
        return portName;
    }

    public int baud() {
        return baud;
    }

    /** Whether the port is open right now. */
    public boolean isConnected() {
        return link() != null;
    }

    @Override
    public void write(byte[] data) throws IOException {
        synchronized (writeLock) {
            SerialPort p = link();
            if (p == null) {
                throw new IOException(describe() + ": not connected (waiting for the port to come back)");
            }
            int off = 0;
            while (off < data.length) {
                int n = p.writeBytes(data, data.length - off, off);
                if (n <= 0) {
                    throw new IOException(describe() + ": write failed"
                            + (n == 0
                                    ? " (nothing drained the port for " + WRITE_TIMEOUT_MS + " ms)"
                                    : " (error " + p.getLastErrorCode() + ")"));
                }
                off += n;
            }
        }
    }

    @Override
    protected String readOnce(SerialPort p, ByteSink sink) {
        int n = p.readBytes(buf, buf.length);
        if (isClosed()) {
            return null;
        }
        if (n > 0) {
            idle = 0;
            sink.onBytes(buf, 0, n, nowMicros());
            return null;
        }
        if (n < 0) {
            return "port lost (read error " + p.getLastErrorCode() + ")";
        }
        if (++idle % IDLE_READS_PER_CHECK == 0 && isPath() && !Files.exists(Path.of(portName))) {
            return "port lost (" + portName + " disappeared)";
        }
        return null;
    }

    @Override
    protected void linkLost() {
        idle = 0;
    }

    @Override
    protected void closeLink(SerialPort p) {
        p.closePort();
    }

    @Override
    protected String connectedMessage(SerialPort p) {
        return describe() + ": connected";
    }

    @Override
    protected String reconnectedMessage(SerialPort p, long downMillis) {
        return describe() + ": reconnected after " + String.format("%.1f", downMillis / 1000.0) + " s";
    }

    @Override
    protected SerialPort open() throws IOException {
        if (isPath() && !Files.exists(Path.of(portName))) {
            throw missing();
        }
        SerialPort p;
        try {
            p = SerialPort.getCommPort(portName);
        } catch (SerialPortInvalidPortException e) {
            throw missing();
        }
        p.setComPortParameters(baud, 8, SerialPort.ONE_STOP_BIT, SerialPort.NO_PARITY);
        p.setFlowControl(SerialPort.FLOW_CONTROL_DISABLED);
        p.setComPortTimeouts(
                SerialPort.TIMEOUT_READ_SEMI_BLOCKING | SerialPort.TIMEOUT_WRITE_BLOCKING,
                READ_TIMEOUT_MS,
                WRITE_TIMEOUT_MS);
        if (p.openPort()) {
            return p;
        }
        int err = p.getLastErrorCode();
        String what = switch (err) {
            case EAGAIN, EBUSY ->
                "port " + portName + " is busy: another program has it open"
                        + " (a SerialForwarder, a terminal, ModemManager?)";
            case EACCES, EPERM ->
                "permission denied on " + portName + " (on Linux add yourself to the 'dialout' group and log in again)";
            // jSerialComm reports 2 both for ENOENT and for "already open in this process".
            case ENOENT ->
                isPath() && !Files.exists(Path.of(portName))
                        ? null
                        : "port " + portName + " is busy: it is already open in this program";
            default -> "cannot open port " + portName + " (error " + err + ")";
        };
        if (what == null) {
            throw missing();
        }
        throw new IOException(describe() + ": " + what);
    }

    private IOException missing() {
        String present =
                SerialPorts.list().stream().map(SerialPorts.PortInfo::path).collect(Collectors.joining(", "));
        return new IOException(describe() + ": port " + portName + " does not exist"
                + (present.isEmpty() ? " (no serial ports found)" : " (ports present: " + present + ")"));
    }

    private boolean isPath() {
        return portName.indexOf('/') >= 0;
    }
}
